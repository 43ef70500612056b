#ifndef DYNDERIV_SOLVER_IDENT_FORCED_IDENTIFICATION_H_
#define DYNDERIV_SOLVER_IDENT_FORCED_IDENTIFICATION_H_

#include "absl/status/statusor.h"
#include "solver/ident/derivative.h"
#include "solver/ident/forced_problem.h"
#include "solver/ident/time_history.h"

namespace dynderiv::ident {

// Identifies the derivatives of a forced simple-harmonic motion from its time
// history with Etkin's linear model (Etkin, "Dynamics of Atmospheric Flight",
// 1972):  C = C0 + A·Δx + B·ẋ·L/V  for C in {Cm, CN}. Pitch gives Cm_alpha
// and Cm_q_plus_alphadot, plunge Cm_alpha and Cm_alphadot, flap Cm_q (and
// the CN twins). Every selected method runs on the same whole periodic
// cycles; each derivative carries its standard error.
absl::StatusOr<IdentificationResult> IdentifyForced(
    const TimeHistory& history, const ForcedOptions& options);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FORCED_IDENTIFICATION_H_
