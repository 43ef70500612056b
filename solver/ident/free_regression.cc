#include <cmath>
#include <numbers>
#include <random>

#include "solver/ident/free_methods.h"
#include "solver/ident/least_squares.h"
#include "solver/numerics/cubic_spline.h"

namespace dynderiv::ident {
namespace {

using numerics::CubicSpline;

// Relative size of the discriminant under which round-off alone could make a
// critically damped response look over- or underdamped.
constexpr double kCriticalRoundOff = 1e-6;

ModalRoots RootsFromCoefficients(double a1, double a2,
                                 const Eigen::Matrix2d& cov) {
  const double d = a1 * a1 + 4.0 * a2;
  const Eigen::RowVector2d gd(2.0 * a1, 4.0);
  const double sd_d = std::sqrt(std::max(0.0, (gd * cov * gd.transpose())(0)));
  ModalRoots roots;
  if (std::abs(d) <=
      std::max(3.0 * sd_d, kCriticalRoundOff * (a1 * a1 + 4 * std::abs(a2)))) {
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

struct Coefficients {
  Eigen::VectorXd coef;
  Eigen::Matrix2d cov;  // of (a1, a2)
  double sigma = 0.0;
  Eigen::VectorXd residual;
};

absl::StatusOr<Coefficients> Regress(const std::vector<double>& tau,
                                     const std::vector<double>& theta) {
  const std::vector<double> j1 = CubicSpline(tau, theta).CumulativeIntegral();
  const std::vector<double> j2 = CubicSpline(tau, j1).CumulativeIntegral();
  const Eigen::Index n = static_cast<Eigen::Index>(tau.size());
  Eigen::MatrixXd A(n, 5);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(i) << 1.0, tau[i], tau[i] * tau[i], j1[i], j2[i];
    y(i) = theta[i];
  }
  absl::StatusOr<LinearFit> fit =
      FitLeastSquares(A, y, "free-vibration regression");
  if (!fit.ok()) return fit.status();
  return Coefficients{fit->coef, fit->covariance.block<2, 2>(3, 3), fit->sigma,
                      fit->residual};
}

// The regressors ∫θ and ∬θ carry integrated noise, which the classical OLS
// covariance ignores (it assumes exact regressors) and so understates. A
// residual bootstrap (Efron & Tibshirani 1993, ch. 9) — resample the
// residuals onto the fitted response, redo the integrals and the fit —
// measures the spread honestly. Seeded, so results are reproducible.
Eigen::Matrix2d BootstrapCovariance(const std::vector<double>& tau,
                                    const std::vector<double>& theta,
                                    const Coefficients& fit) {
  constexpr int kReplicates = 40;
  const size_t n = tau.size();
  std::vector<double> fitted(n);
  for (size_t i = 0; i < n; ++i) {
    fitted[i] = theta[i] - fit.residual(static_cast<Eigen::Index>(i));
  }
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  std::vector<Eigen::Vector2d> samples;
  std::vector<double> replicate(n);
  for (int b = 0; b < kReplicates; ++b) {
    for (size_t i = 0; i < n; ++i) {
      replicate[i] =
          fitted[i] + fit.residual(static_cast<Eigen::Index>(pick(rng)));
    }
    absl::StatusOr<Coefficients> r = Regress(tau, replicate);
    if (r.ok()) samples.emplace_back(r->coef(3), r->coef(4));
  }
  if (samples.size() < 10) return fit.cov;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& s : samples) mean += s / static_cast<double>(samples.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& s : samples) {
    cov += (s - mean) * (s - mean).transpose() /
           static_cast<double>(samples.size() - 1);
  }
  // Never report less than the classical figure.
  for (int i = 0; i < 2; ++i) cov(i, i) = std::max(cov(i, i), fit.cov(i, i));
  return cov;
}

}  // namespace

absl::StatusOr<RegressionOutput> IntegralEquationRegression(
    const FreeProblem& problem) {
  absl::StatusOr<Coefficients> fit = Regress(problem.tau, problem.theta);
  if (!fit.ok()) return fit.status();
  const double a1 = fit->coef(3);
  const double a2 = fit->coef(4);
  const Eigen::Matrix2d cov =
      BootstrapCovariance(problem.tau, problem.theta, *fit);

  RegressionOutput result;
  FreeEstimate& out = result.estimate;
  out.roots = RootsFromCoefficients(a1, a2, cov);
  // Directly from the coefficients: no regime assumption.
  out.cm_alpha = problem.inertia * a2;
  out.cm_alpha_se = problem.inertia * std::sqrt(cov(1, 1));
  out.cm_damping = problem.damping + problem.inertia * a1;
  out.cm_damping_se = problem.inertia * std::sqrt(cov(0, 0));
  if (out.roots.regime == DampingRegime::kOscillatory) {
    out.cycles = static_cast<int>(out.roots.nu * problem.tau.back() /
                                  (2.0 * std::numbers::pi));
  }
  // θ'' = a1·θ' + a2·θ + a3 rests at θ_eq = −a3/a2, a3 = 2·c2.
  result.equilibrium = a2 != 0.0 ? -2.0 * fit->coef(2) / a2 : 0.0;
  result.noise_sigma = fit->sigma;
  return result;
}

absl::StatusOr<FreeEstimate> FreeRegressionMethod(const FreeProblem& problem) {
  return problem.regression;
}

}  // namespace dynderiv::ident
