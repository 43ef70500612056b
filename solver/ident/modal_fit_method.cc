#include <cmath>
#include <numbers>

#include "absl/strings/str_format.h"
#include "solver/ident/free_methods.h"
#include "solver/ident/least_squares.h"

namespace dynderiv::ident {
namespace {

// Parameters: [θ_eq, a, b, nonlinear roots...]. Evaluates the response and
// its gradient for one regime.
void Evaluate(DampingRegime regime, double tau, const Eigen::VectorXd& p,
              double& f, Eigen::RowVectorXd& grad) {
  const double e = p(0), a = p(1), b = p(2);
  switch (regime) {
    case DampingRegime::kOscillatory: {
      const double lambda = p(3), nu = p(4);
      const double E = std::exp(lambda * tau);
      const double c = std::cos(nu * tau), s = std::sin(nu * tau);
      f = e + E * (a * c + b * s);
      grad << 1.0, E * c, E * s, tau * E * (a * c + b * s),
          tau * E * (-a * s + b * c);
      return;
    }
    case DampingRegime::kOverdamped: {
      const double E1 = std::exp(p(3) * tau), E2 = std::exp(p(4) * tau);
      f = e + a * E1 + b * E2;
      grad << 1.0, E1, E2, a * tau * E1, b * tau * E2;
      return;
    }
    case DampingRegime::kCritical: {
      const double E = std::exp(p(3) * tau);
      f = e + (a + b * tau) * E;
      grad << 1.0, E, tau * E, tau * (a + b * tau) * E;
      return;
    }
  }
}

struct Linearization {
  Eigen::MatrixXd J;
  Eigen::VectorXd residual;
};

Linearization Linearize(const FreeProblem& problem, DampingRegime regime,
                        const Eigen::VectorXd& p) {
  const Eigen::Index n = static_cast<Eigen::Index>(problem.tau.size());
  Linearization lin{Eigen::MatrixXd(n, p.size()), Eigen::VectorXd(n)};
  Eigen::RowVectorXd grad(p.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    double f = 0.0;
    Evaluate(regime, problem.tau[i], p, f, grad);
    lin.J.row(i) = grad;
    lin.residual(i) = problem.theta[i] - f;
  }
  return lin;
}

// Nonlinear root parameters seeded from the regression.
Eigen::VectorXd InitialRoots(const ModalRoots& r) {
  switch (r.regime) {
    case DampingRegime::kOscillatory:
      return Eigen::Vector2d(r.lambda, r.nu);
    case DampingRegime::kOverdamped:
      return Eigen::Vector2d(r.s1, r.s2);
    case DampingRegime::kCritical:
      return Eigen::VectorXd::Constant(1, r.s1);
  }
  return {};
}

}  // namespace

absl::StatusOr<FreeEstimate> ModalFitMethod(const FreeProblem& problem) {
  const DampingRegime regime = problem.regression.roots.regime;
  const Eigen::VectorXd roots0 = InitialRoots(problem.regression.roots);
  Eigen::VectorXd p(3 + roots0.size());
  p << problem.equilibrium, 0.0, 0.0, roots0;

  // Linear amplitudes for the seeded roots: the partial derivatives with
  // respect to (θ_eq, a, b) are the linear basis itself.
  {
    Linearization lin = Linearize(problem, regime, p);
    absl::StatusOr<LinearFit> amplitudes = FitLeastSquares(
        lin.J.leftCols(3), lin.residual + lin.J.leftCols(3) * p.head(3),
        "modal fit start");
    if (!amplitudes.ok()) return amplitudes.status();
    p.head(3) = amplitudes->coef;
  }

  // Gauss–Newton with step halving.
  Linearization lin = Linearize(problem, regime, p);
  double rss = lin.residual.squaredNorm();
  bool converged = false;
  for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
    absl::StatusOr<LinearFit> step =
        FitLeastSquares(lin.J, lin.residual, "modal fit");
    if (!step.ok()) return step.status();
    double factor = 1.0;
    for (int halving = 0; halving < 30; ++halving, factor *= 0.5) {
      const Eigen::VectorXd trial = p + factor * step->coef;
      Linearization trial_lin = Linearize(problem, regime, trial);
      const double trial_rss = trial_lin.residual.squaredNorm();
      if (std::isfinite(trial_rss) && trial_rss <= rss) {
        const double change =
            (factor * step->coef.tail(roots0.size())).cwiseAbs().maxCoeff() /
            std::max(1e-300, p.tail(roots0.size()).cwiseAbs().maxCoeff());
        p = trial;
        lin = std::move(trial_lin);
        converged = change < 1e-13 || rss - trial_rss <= 1e-15 * rss;
        rss = trial_rss;
        break;
      }
    }
  }

  // Covariance σ²(JᵀJ)⁻¹ at the optimum.
  absl::StatusOr<LinearFit> final_step =
      FitLeastSquares(lin.J, lin.residual, "modal fit");
  if (!final_step.ok()) return final_step.status();
  const Eigen::Index k = roots0.size();
  const Eigen::MatrixXd root_cov =
      final_step->covariance.bottomRightCorner(k, k);

  ModalRoots roots;
  roots.regime = regime;
  if (regime == DampingRegime::kOscillatory) {
    roots.lambda = p(3);
    roots.nu = std::abs(p(4));
  } else {
    roots.s1 = p(3);
    roots.s2 = regime == DampingRegime::kOverdamped ? p(4) : p(3);
  }
  FreeEstimate out;
  DerivativesFromRoots(problem, roots, root_cov, out);
  if (regime == DampingRegime::kOscillatory) {
    out.cycles = static_cast<int>(roots.nu * problem.tau.back() /
                                  (2.0 * std::numbers::pi));
  }
  if (!converged) {
    out.warnings.emplace_back(
        "fit: Gauss-Newton did not converge in 100 iterations; the modal "
        "fit is unreliable");
  }
  return out;
}

}  // namespace dynderiv::ident
