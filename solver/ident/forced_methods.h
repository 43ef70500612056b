#ifndef DYNDERIV_SOLVER_IDENT_FORCED_METHODS_H_
#define DYNDERIV_SOLVER_IDENT_FORCED_METHODS_H_

#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "solver/ident/forced_problem.h"

namespace dynderiv::ident {

// In-phase (static, per radian) and out-of-phase (rate, per L/V) derivative
// of one response channel, with one-standard-error uncertainties.
struct ForcedEstimate {
  double static_value = 0.0;
  double static_se = 0.0;
  double rate_value = 0.0;
  double rate_se = 0.0;
  // Relative cycle-to-cycle standard deviation (methods that work per cycle).
  double static_spread = 0.0;
  double rate_spread = 0.0;
  std::vector<std::string> warnings;
};

// One identification method for forced motions.
using ForcedMethodFn = absl::StatusOr<ForcedEstimate> (*)(
    const ForcedProblem& problem, const std::string& response);

// Integral method: per whole cycle, the Galerkin projection of the response
// onto (1, Δx, ẋ) with trapezoidal weights — ∮C·Δx dt and ∮C·ẋ dt, the
// latter the work (hysteresis-loop area) per cycle; averaged over cycles.
absl::StatusOr<ForcedEstimate> IntegralMethod(const ForcedProblem& problem,
                                              const std::string& response);
// Finite Fourier transform at the forcing frequency over the whole window
// (Filon-type weights, exact on non-uniform sampling): C(iω)/x(iω).
absl::StatusOr<ForcedEstimate> FourierMethod(const ForcedProblem& problem,
                                             const std::string& response);
// Chirp-z transform on a ±10 % band around the forcing frequency of the
// uniformly resampled window; derivatives at the forcing bin, and a warning
// when the response spectrum peaks elsewhere.
absl::StatusOr<ForcedEstimate> ChirpZMethod(const ForcedProblem& problem,
                                            const std::string& response);
// Phase method: amplitude ratio |C1|/|x1| and phase lead φ of the fitted
// fundamentals: A = |H|·cos φ, B = |H|·sin φ / ω.
absl::StatusOr<ForcedEstimate> PhaseMethod(const ForcedProblem& problem,
                                           const std::string& response);
// Linear least squares C = C0 + A·Δx + B·ẋ on the measured motion channels
// (QR), with the classical standard errors.
absl::StatusOr<ForcedEstimate> RegressionMethod(const ForcedProblem& problem,
                                                const std::string& response);

struct ForcedMethod {
  absl::string_view key;
  ForcedMethodFn fn;
};

// The registry: config key → method, in report order.
std::span<const ForcedMethod> ForcedMethods();

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FORCED_METHODS_H_
