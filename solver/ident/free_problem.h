#ifndef DYNDERIV_SOLVER_IDENT_FREE_PROBLEM_H_
#define DYNDERIV_SOLVER_IDENT_FREE_PROBLEM_H_

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "solver/ident/derivative.h"
#include "solver/ident/time_history.h"

namespace dynderiv::ident {

// Single-degree-of-freedom free pitch vibration, nondimensional:
//   I*·θ'' + c*·θ' = Cm(t*),  Cm = Cm0 + Cmα·θ + Cd·θ',  Cd = Cmq + Cmα̇,
// so θ'' = a1·θ' + a2·θ + a3 with a1 = (Cd − c*)/I*, a2 = Cmα/I*, and the
// characteristic roots s satisfy s² − a1·s − a2 = 0.
struct FreeOptions {
  double inertia = 0.0;              // I* = I·V∞²/(q∞·S·L³), > 0
  double damping = 0.0;              // c* = c·V∞/(q∞·S·L²), >= 0
  std::vector<std::string> methods;  // empty = every free method
};

enum class DampingRegime { kOscillatory, kOverdamped, kCritical };
absl::string_view DampingRegimeName(DampingRegime regime);

// Characteristic roots: λ ± iν (oscillatory), s1, s2 (overdamped) or a
// double root s1 = s2 (critical).
struct ModalRoots {
  DampingRegime regime = DampingRegime::kOscillatory;
  double lambda = 0.0;  // oscillatory: real part
  double nu = 0.0;      // oscillatory: damped angular frequency
  double s1 = 0.0;      // overdamped / critical
  double s2 = 0.0;
};

// Cmα and Cmq + Cmα̇ of one free-motion method, with standard errors.
struct FreeEstimate {
  ModalRoots roots;
  double cm_alpha = 0.0;
  double cm_alpha_se = 0.0;
  double cm_damping = 0.0;  // Cmq + Cmα̇ per L/V
  double cm_damping_se = 0.0;
  int cycles = 0;  // oscillation cycles seen (0 when not oscillating)
  std::vector<std::string> warnings;
};

struct FreeProblem {
  double inertia = 0.0;
  double damping = 0.0;
  double t0 = 0.0;
  std::vector<double> tau;    // t* − t0
  std::vector<double> theta;  // radians
  // The linear-regression identification, computed while preparing: it
  // decides the damping regime and seeds the nonlinear fits.
  FreeEstimate regression;
  double equilibrium = 0.0;  // θ_eq = −a3/a2, radians
  double noise_sigma = 0.0;  // residual standard deviation of the regression
};

// Validates and converts the history, then runs the regression.
absl::StatusOr<FreeProblem> PrepareFreeProblem(const TimeHistory& history,
                                               const FreeOptions& options);

// Cmα = I*·a2 and Cd = c* + I*·a1 from the roots, with the standard errors
// propagated from the covariance of the root parameters (λ, ν), (s1, s2) or
// (s) in that order.
void DerivativesFromRoots(const FreeProblem& problem, const ModalRoots& roots,
                          const Eigen::MatrixXd& root_covariance,
                          FreeEstimate& out);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FREE_PROBLEM_H_
