#ifndef DYNDERIV_SOLVER_IDENT_FREE_IDENTIFICATION_H_
#define DYNDERIV_SOLVER_IDENT_FREE_IDENTIFICATION_H_

#include "absl/status/statusor.h"
#include "solver/ident/derivative.h"
#include "solver/ident/free_problem.h"
#include "solver/ident/time_history.h"

namespace dynderiv::ident {

// Identifies Cm_alpha and Cm_q_plus_alphadot from a single-degree-of-freedom
// free pitch response with known I* and c* (the free-vibration model of
// Liu et al., Math. Probl. Eng. 2015), detecting whether the response is
// oscillatory, overdamped or critically damped. Methods that do not apply to
// the detected regime are skipped with a warning.
absl::StatusOr<IdentificationResult> IdentifyFree(const TimeHistory& history,
                                                  const FreeOptions& options);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FREE_IDENTIFICATION_H_
