#ifndef DYNDERIV_SOLVER_IDENT_FREE_METHODS_H_
#define DYNDERIV_SOLVER_IDENT_FREE_METHODS_H_

#include <span>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "solver/ident/free_problem.h"

namespace dynderiv::ident {

using FreeMethodFn = absl::StatusOr<FreeEstimate> (*)(const FreeProblem&);

// Linear regression by QR on the twice-integrated equation of motion
//   θ(τ) = c0 + c1·τ + c2·τ² + a1·∫θ + a2·∬θ
// (integrals by cubic spline, which average the noise rather than amplify it
// as differentiation would). Valid in every damping regime; it decides the
// regime from the discriminant a1² + 4·a2. Also returns θ_eq and the
// residual standard deviation.
struct RegressionOutput {
  FreeEstimate estimate;
  double equilibrium = 0.0;
  double noise_sigma = 0.0;
};
absl::StatusOr<RegressionOutput> IntegralEquationRegression(
    const FreeProblem& problem);

// The regression above, as a registry entry.
absl::StatusOr<FreeEstimate> FreeRegressionMethod(const FreeProblem& problem);

// Modal fit: nonlinear least squares (Gauss–Newton) of the regime's exact
// response — θ_eq + e^{λτ}(a·cos ντ + b·sin ντ), θ_eq + a·e^{s1τ} + b·e^{s2τ}
// or θ_eq + (a + bτ)·e^{sτ} — started from the regression's roots.
absl::StatusOr<FreeEstimate> ModalFitMethod(const FreeProblem& problem);

// Logarithmic decrement over successive extrema (oscillatory responses):
// λ from the decay of |θ_n − θ_eq|, ν from the spacing π/ν of the extrema.
absl::StatusOr<FreeEstimate> LogDecrementMethod(const FreeProblem& problem);

struct FreeMethod {
  absl::string_view key;
  FreeMethodFn fn;
};

std::span<const FreeMethod> FreeMethods();

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FREE_METHODS_H_
