#ifndef DYNDERIV_SERVER_RUN_RECORDER_H_
#define DYNDERIV_SERVER_RUN_RECORDER_H_

#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "dynderiv/v1/service.pb.h"
#include "server/derivative_proto.h"
#include "server/run_record.h"
#include "solver/run/cancel_token.h"
#include "solver/run/run_observer.h"

namespace dynderiv::server {

// The observer of a run the daemon keeps (PyFR's plugin idea): samples and
// residuals in batches, progress and per-cycle derivatives as the case's
// events, all into a sink (the store, or the daemon seen from a cluster
// node). Everything up to a checkpoint is in the sink before the run goes
// on past it. A sink failure stops the run (through `stop`) and is
// reported by Finish().
class RunRecorder : public run::RunObserver {
 public:
  RunRecorder(RunRecordSink& sink, run::CancelToken& stop)
      : sink_(sink), stop_(stop) {}

  void OnIteration(int iteration, double residual,
                   const loads::Coefficients& coefficients) override;
  void OnStep(const run::StepSample& sample) override;
  void OnProgress(const run::RunProgress& progress) override;
  void OnCycle(int cycle, const ident::IdentificationResult& result) override;
  void OnCheckpoint(int step) override;

  // The reference values and provenance the per-cycle derivative events
  // carry (the time of each is the cycle's).
  void SetDerivativeContext(const DerivativeContext& context) {
    context_ = context;
  }

  // A notice in the event log.
  void Message(const std::string& text);
  // Writes what is buffered and the last progress; the first store error.
  absl::Status Finish();

 private:
  using Clock = std::chrono::steady_clock;
  void Flush();
  void Publish(v1::CaseEvent event);
  void Fail(const absl::Status& s);

  RunRecordSink& sink_;
  run::CancelToken& stop_;
  absl::Status status_;
  std::vector<run::StepSample> samples_;
  std::vector<std::pair<int, double>> residuals_;
  int residual_count_ = 0;
  Clock::time_point last_flush_ = Clock::now();
  Clock::time_point last_progress_{};
  v1::Progress progress_;
  bool progress_pending_ = false;
  DerivativeContext context_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_RUN_RECORDER_H_
