#ifndef DYNDERIV_SOLVER_RUN_RUN_HISTORY_H_
#define DYNDERIV_SOLVER_RUN_RUN_HISTORY_H_

#include <string>

#include "absl/strings/string_view.h"
#include "solver/ident/time_history.h"
#include "solver/run/run_observer.h"

namespace dynderiv::run {

// The history of an unsteady run, grown one physical step at a time. The
// per-cycle identification reads it in place: nothing is copied per step
// or per cycle, so a run of N steps costs O(N) in history, not O(N²).
class RunHistory {
 public:
  void Append(const StepSample& sample) {
    history_.Append(sample.t, sample.channels);
  }
  const ident::TimeHistory& view() const { return history_; }
  size_t size() const { return history_.size(); }
  // Continues a checkpointed history.
  void Restore(ident::TimeHistory history) { history_ = std::move(history); }
  // Hands the history over at the end of a run.
  ident::TimeHistory Release() { return std::move(history_); }

  // The mean of a channel over the samples with lo < t <= hi (a whole
  // number of periods without the repeated endpoint); 0 with no sample.
  // REQUIRES: view().Has(name).
  double Mean(absl::string_view name, double lo, double hi) const;

  // The physical steps (step 0, the steady start, excluded) whose inner
  // residual dropped fewer than `target` orders, and the worst drop.
  struct CappedSteps {
    int count = 0;
    int steps = 0;
    double worst_drop = 0.0;
  };
  CappedSteps StepsShortOf(double target) const;

 private:
  ident::TimeHistory history_;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_RUN_HISTORY_H_
