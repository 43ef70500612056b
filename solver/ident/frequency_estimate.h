#ifndef DYNDERIV_SOLVER_IDENT_FREQUENCY_ESTIMATE_H_
#define DYNDERIV_SOLVER_IDENT_FREQUENCY_ESTIMATE_H_

#include <span>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

// Angular frequency (per unit t) of the dominant oscillation of x(t): a first
// guess from the spacing of upward mean crossings (with hysteresis against
// noise), refined by a nonlinear least-squares sinusoid fit (Gauss–Newton on
// mean, cosine, sine amplitudes and ω), which is exact for a pure sinusoid on
// any sampling. Fails, naming `channel`, when x has fewer than two whole
// oscillations.
absl::StatusOr<double> EstimateFrequency(std::span<const double> t,
                                         std::span<const double> x,
                                         absl::string_view channel);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FREQUENCY_ESTIMATE_H_
