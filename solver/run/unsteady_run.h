#ifndef DYNDERIV_SOLVER_RUN_UNSTEADY_RUN_H_
#define DYNDERIV_SOLVER_RUN_UNSTEADY_RUN_H_

#include "absl/status/statusor.h"
#include "solver/run/case_run.h"

namespace dynderiv::run {

// The time loop of forced (pitch, plunge, flap) and free motions; RunCase
// dispatches here.
// REQUIRES: plan.kind is kPitch, kPlunge, kFlap or kFree.
absl::StatusOr<CaseResult> RunUnsteady(const spec::FlowSetup& setup,
                                       const spec::RunPlan& plan,
                                       const RunControls& controls);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_UNSTEADY_RUN_H_
