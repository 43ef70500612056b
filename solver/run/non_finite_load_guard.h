#ifndef DYNDERIV_SOLVER_RUN_NON_FINITE_LOAD_GUARD_H_
#define DYNDERIV_SOLVER_RUN_NON_FINITE_LOAD_GUARD_H_

#include "solver/run/step_plugin.h"

namespace dynderiv::run {

// Ends the run at the first non-finite load coefficient, naming the step
// and what to change: a NaN would otherwise travel into the
// identification and the store. Stateless, so nothing to checkpoint.
class NonFiniteLoadGuard : public StepPlugin {
 public:
  absl::Status CheckSample(const StepSample& sample) override;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_NON_FINITE_LOAD_GUARD_H_
