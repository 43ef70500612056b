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
  // iterations did not converge (by the inner_converged channel; in a
  // history without it, those whose residual dropped fewer than `target`
  // orders), and the worst drop among them.
  struct CappedSteps {
    int count = 0;
    int steps = 0;
    double worst_drop = 0.0;
    double worst_load_change = 0.0;  // kLoadChange, where recorded
  };
  CappedSteps StepsShortOf(double target) const;

  // The amplitude a channel's inner iterations are judged against (the
  // Cauchy test's scale): half its range over the last `steps_per_cycle`
  // + 1 samples, and at least the last step's change times
  // steps_per_cycle/2π (what a sinusoid changing that fast has; it
  // counts from the first step, before the range has grown). A free motion
  // (steps_per_cycle 0) has no cycle: half the range of the whole record,
  // and at least |value at step 0| (the load of the initial displacement).
  // 0 for a channel with fewer than two samples.
  double AmplitudeOf(absl::string_view name, int steps_per_cycle) const;

  // The largest initial_residual of the last `steps_per_cycle` steps (of
  // every step for a free motion, 0), leaving out the steady start and
  // step 1, whose start from the steady flow is no measure of the cycle:
  // the floor of the next step's reference (DualTimeStepper).
  double ResidualFloor(int steps_per_cycle) const;

 private:
  ident::TimeHistory history_;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_RUN_HISTORY_H_
