#include "solver/ident/free_problem.h"

#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "solver/ident/free_methods.h"

namespace dynderiv::ident {

absl::string_view DampingRegimeName(DampingRegime regime) {
  switch (regime) {
    case DampingRegime::kOscillatory:
      return "oscillatory";
    case DampingRegime::kOverdamped:
      return "overdamped";
    case DampingRegime::kCritical:
      return "critical";
  }
  return "?";
}

absl::StatusOr<FreeProblem> PrepareFreeProblem(const TimeHistory& history,
                                               const FreeOptions& options) {
  if (!(std::isfinite(options.inertia) && options.inertia > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("inertia I* must be > 0 (got ", options.inertia,
                     "); it is I·V²/(q·S·L³)"));
  }
  if (!(std::isfinite(options.damping) && options.damping >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("damping c* must be >= 0 (got ", options.damping,
                     "); it is c·V/(q·S·L²)"));
  }
  if (absl::Status s = history.Validate(20); !s.ok()) return s;
  const absl::string_view column = history.Has(kThetaDeg)   ? kThetaDeg
                                   : history.Has(kAlphaDeg) ? kAlphaDeg
                                                            : "";
  if (column.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "free-vibration identification needs the response angle: a column '",
        kThetaDeg, "' (or '", kAlphaDeg, "')"));
  }
  const std::vector<double>& deg = history.Channel(column);
  if (absl::Status s = RequireVarying(deg, column); !s.ok()) return s;

  FreeProblem p;
  p.inertia = options.inertia;
  p.damping = options.damping;
  p.t0 = history.time().front();
  for (size_t i = 0; i < history.size(); ++i) {
    p.tau.push_back(history.time()[i] - p.t0);
    p.theta.push_back(deg[i] * std::numbers::pi / 180.0);
  }
  absl::StatusOr<RegressionOutput> regression = IntegralEquationRegression(p);
  if (!regression.ok()) return regression.status();
  p.regression = std::move(regression->estimate);
  p.equilibrium = regression->equilibrium;
  p.noise_sigma = regression->noise_sigma;
  return p;
}

void DerivativesFromRoots(const FreeProblem& problem, const ModalRoots& roots,
                          const Eigen::MatrixXd& root_covariance,
                          FreeEstimate& out) {
  const double I = problem.inertia;
  Eigen::RowVectorXd g_alpha, g_damp;
  switch (roots.regime) {
    case DampingRegime::kOscillatory:
      out.cm_alpha = -I * (roots.lambda * roots.lambda + roots.nu * roots.nu);
      out.cm_damping = problem.damping + 2.0 * I * roots.lambda;
      g_alpha = Eigen::RowVector2d(-2 * I * roots.lambda, -2 * I * roots.nu);
      g_damp = Eigen::RowVector2d(2 * I, 0.0);
      break;
    case DampingRegime::kOverdamped:
      out.cm_alpha = -I * roots.s1 * roots.s2;
      out.cm_damping = problem.damping + I * (roots.s1 + roots.s2);
      g_alpha = Eigen::RowVector2d(-I * roots.s2, -I * roots.s1);
      g_damp = Eigen::RowVector2d(I, I);
      break;
    case DampingRegime::kCritical:
      out.cm_alpha = -I * roots.s1 * roots.s1;
      out.cm_damping = problem.damping + 2.0 * I * roots.s1;
      g_alpha = Eigen::RowVectorXd::Constant(1, -2 * I * roots.s1);
      g_damp = Eigen::RowVectorXd::Constant(1, 2 * I);
      break;
  }
  out.roots = roots;
  out.cm_alpha_se =
      std::sqrt((g_alpha * root_covariance * g_alpha.transpose())(0));
  out.cm_damping_se =
      std::sqrt((g_damp * root_covariance * g_damp.transpose())(0));
}

}  // namespace dynderiv::ident
