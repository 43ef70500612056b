#ifndef DYNDERIV_SERVER_RUN_RECORD_H_
#define DYNDERIV_SERVER_RUN_RECORD_H_

#include <cstdint>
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
// daemon over the network from a cluster node (the worker's sink).
class RunRecordSink {
 public:
  virtual ~RunRecordSink() = default;
  // An error stops the run (RunRecorder cancels it).
  virtual absl::Status Record(RunRecordBatch batch) = 0;
};

class CaseStore;
class HistoryStore;
class EventHub;

// Into the store: samples and residuals appended, events logged, watchers
// woken.
class StoreRecordSink : public RunRecordSink {
 public:
  StoreRecordSink(int64_t case_id, CaseStore& cases, HistoryStore& history,
                  EventHub& hub)
      : case_id_(case_id), cases_(cases), history_(history), hub_(hub) {}

  absl::Status Record(RunRecordBatch batch) override;
  // Record() for a batch that may have been stored already (sent again
  // after its answer was lost): the samples from its first step on and the
  // residuals from its first iteration on are dropped first.
  absl::Status Replace(RunRecordBatch batch);

 private:
  const int64_t case_id_;
  CaseStore& cases_;
  HistoryStore& history_;
  EventHub& hub_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_RUN_RECORD_H_
