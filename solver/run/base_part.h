#ifndef DYNDERIV_SOLVER_RUN_BASE_PART_H_
#define DYNDERIV_SOLVER_RUN_BASE_PART_H_

#include "absl/status/statusor.h"
#include "solver/ident/forced_problem.h"
#include "solver/ident/time_history.h"

namespace dynderiv::run {

// The derivatives of a wake grid's base alone: `history`'s motion
// channels with its CN_base and Cm_base in the place of CN and Cm,
// identified as the total's were (`options`) over the total's window
// (`total`'s whole cycles ending at the record's end), not over one its
// own periodicity test would choose. The identification is linear in the
// loads over one window, so the forebody's derivatives are the total's
// less these. A flat base in inviscid flow carries no normal force (its
// pressure acts along x): a CN_base that does not vary is left out, so
// only Cm's derivatives come back, where a constant CN would stop the
// identification.
// REQUIRES: history.Has("CN_base") and history.Has("Cm_base"); `total`
// identified from `history` with `options`, total.cycles_used > 0.
absl::StatusOr<ident::IdentificationResult> IdentifyBasePart(
    const ident::TimeHistory& history, const ident::ForcedOptions& options,
    const ident::IdentificationResult& total);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_BASE_PART_H_
