#ifndef DYNDERIV_SERVER_RUN_RECORD_H_
#define DYNDERIV_SERVER_RUN_RECORD_H_

#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "dynderiv/v1/service.pb.h"
#include "solver/run/run_observer.h"

namespace dynderiv::server {

// What a run records between two flushes, in the order it goes into the
// store: samples, residuals, then the events (progress, per-cycle
// derivatives, notices).
struct RunRecordBatch {
  std::vector<run::StepSample> samples;
  std::vector<std::pair<int, double>> residuals;
  std::vector<v1::CaseEvent> events;

  bool empty() const {
    return samples.empty() && residuals.empty() && events.empty();
  }
};

// Where a run's record goes: the daemon's store (StoreRecordSink), or the
// daemon over the network from a cluster node (ReportingSink).
class RunRecordSink {
 public:
  virtual ~RunRecordSink() = default;
  // An error stops the run (RunRecorder cancels it).
  virtual absl::Status Record(RunRecordBatch batch) = 0;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_RUN_RECORD_H_
