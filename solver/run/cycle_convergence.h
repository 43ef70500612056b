#ifndef DYNDERIV_SOLVER_RUN_CYCLE_CONVERGENCE_H_
#define DYNDERIV_SOLVER_RUN_CYCLE_CONVERGENCE_H_

#include <vector>

namespace dynderiv::run {

// The auto-termination of forced motions: the run has converged once the
// derivatives identified after a cycle differ from those of the cycle
// before by less than the tolerance, relative to each value (a value near
// zero is judged against 1 % of the largest of the list, so a vanishing
// derivative does not block convergence).
class CycleConvergence {
 public:
  // REQUIRES: tolerance > 0.
  explicit CycleConvergence(double tolerance) : tolerance_(tolerance) {}

  // One more identified cycle's derivative values (the same list, in the
  // same order, every cycle). Returns converged().
  bool Add(const std::vector<double>& values);
  bool converged() const { return state_.converged; }
  int cycles_identified() const { return state_.cycles_identified; }

  // What a checkpoint keeps so that a resumed run decides as an
  // uninterrupted one would.
  struct State {
    int cycles_identified = 0;
    std::vector<double> last_values;
    bool converged = false;
  };
  const State& state() const { return state_; }
  void Restore(State state) { state_ = std::move(state); }

 private:
  double tolerance_;
  State state_;
};

// The largest relative change from `before` to `after` by the rule above;
// infinite when the lists are empty or of different lengths.
double RelativeChange(const std::vector<double>& after,
                      const std::vector<double>& before);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_CYCLE_CONVERGENCE_H_
