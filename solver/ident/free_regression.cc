#include <cmath>
#include <numbers>

#include "solver/ident/cubic_spline.h"
#include "solver/ident/free_methods.h"
#include "solver/ident/least_squares.h"

namespace dynderiv::ident {
namespace {

// Relative size of the discriminant under which round-off alone could make a
// critically damped response look over- or underdamped.
constexpr double kCriticalRoundOff = 1e-6;

ModalRoots RootsFromCoefficients(double a1, double a2,
                                 const Eigen::Matrix2d& cov) {
  const double d = a1 * a1 + 4.0 * a2;
  const Eigen::RowVector2d gd(2.0 * a1, 4.0);
  const double sd_d = std::sqrt(std::max(0.0, (gd * cov * gd.transpose())(0)));
  ModalRoots roots;
  if (std::abs(d) <= std::max(3.0 * sd_d,
                              kCriticalRoundOff * (a1 * a1 + 4 * std::abs(a2)))) {
    roots.regime = DampingRegime::kCritical;
    roots.s1 = roots.s2 = 0.5 * a1;
  } else if (d < 0.0) {
    roots.regime = DampingRegime::kOscillatory;
    roots.lambda = 0.5 * a1;
    roots.nu = 0.5 * std::sqrt(-d);
  } else {
    roots.regime = DampingRegime::kOverdamped;
    roots.s1 = 0.5 * (a1 + std::sqrt(d));
    roots.s2 = 0.5 * (a1 - std::sqrt(d));
  }
  return roots;
}

}  // namespace

absl::StatusOr<FreeEstimate> IntegralEquationRegression(
    const FreeProblem& problem, double* equilibrium) {
  const std::vector<double>& tau = problem.tau;
  const std::vector<double> j1 = CubicSpline(tau, problem.theta).CumulativeIntegral();
  const std::vector<double> j2 = CubicSpline(tau, j1).CumulativeIntegral();
  const Eigen::Index n = static_cast<Eigen::Index>(tau.size());
  Eigen::MatrixXd A(n, 5);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(i) << 1.0, tau[i], tau[i] * tau[i], j1[i], j2[i];
    y(i) = problem.theta[i];
  }
  absl::StatusOr<LinearFit> fit =
      FitLeastSquares(A, y, "free-vibration regression");
  if (!fit.ok()) return fit.status();
  const double a1 = fit->coef(3);
  const double a2 = fit->coef(4);
  const Eigen::Matrix2d cov = fit->covariance.block<2, 2>(3, 3);

  FreeEstimate out;
  out.roots = RootsFromCoefficients(a1, a2, cov);
  // Directly from the coefficients: no regime assumption.
  out.cm_alpha = problem.inertia * a2;
  out.cm_alpha_se = problem.inertia * std::sqrt(cov(1, 1));
  out.cm_damping = problem.damping + problem.inertia * a1;
  out.cm_damping_se = problem.inertia * std::sqrt(cov(0, 0));
  if (out.roots.regime == DampingRegime::kOscillatory) {
    out.cycles = static_cast<int>(out.roots.nu * tau.back() /
                                  (2.0 * std::numbers::pi));
  }
  // θ'' = a1·θ' + a2·θ + a3 rests at θ_eq = −a3/a2, a3 = 2·c2.
  *equilibrium = a2 != 0.0 ? -2.0 * fit->coef(2) / a2 : 0.0;
  return out;
}

absl::StatusOr<FreeEstimate> FreeRegressionMethod(const FreeProblem& problem) {
  return problem.regression;
}

}  // namespace dynderiv::ident
