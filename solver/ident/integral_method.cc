#include <algorithm>
#include <cmath>

#include "solver/ident/forced_methods.h"
#include "solver/ident/fourier_weights.h"
#include "solver/ident/motion_projection.h"

namespace dynderiv::ident {
namespace {

struct Moments {
  double mean = 0.0;
  double stddev = 0.0;  // sample standard deviation (0 for one value)
};

Moments MeanAndSpread(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.stddev = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return m;
}

// Standard error of a mean over cycles: the scatter once there are enough
// cycles to estimate it, the propagated noise otherwise.
double StdErrorOverCycles(const Moments& m, const std::vector<double>& var) {
  const double n = static_cast<double>(var.size());
  if (var.size() >= 3) return m.stddev / std::sqrt(n);
  double total = 0.0;
  for (double v : var) total += v;
  return std::sqrt(total) / n;
}

double RelativeSpread(const Moments& m) {
  return m.mean != 0.0 ? m.stddev / std::abs(m.mean) : 0.0;
}

}  // namespace

absl::StatusOr<ForcedEstimate> IntegralMethod(const ForcedProblem& problem,
                                              const std::string& response) {
  const std::vector<double>& y = problem.responses.at(response);
  const double sigma = problem.noise_sigma.at(response);
  const Eigen::MatrixXd basis =
      MotionBasis(problem.dx_model, problem.rate_model);
  const Eigen::Map<const Eigen::VectorXd> y_vec(
      y.data(), static_cast<Eigen::Index>(y.size()));

  std::vector<double> a_values, b_values, a_var, b_var;
  for (int c = 0; c < problem.cycles; ++c) {
    const double b = problem.window_end - c * problem.period;
    const double a = std::max(problem.window_start, b - problem.period);
    const std::vector<std::complex<double>> w =
        FourierWeights(problem.t, a, b, 0.0);
    Eigen::MatrixXd W(3, basis.rows());
    for (Eigen::Index i = 0; i < basis.rows(); ++i) {
      W.col(i) = std::real(w[i]) * basis.row(i).transpose();
    }
    absl::StatusOr<ProjectionEstimate> e =
        SolveMotionProjection(W, basis, y_vec, sigma);
    if (!e.ok()) return e.status();
    a_values.push_back(e->theta(1));
    b_values.push_back(e->theta(2));
    a_var.push_back(e->covariance(1, 1));
    b_var.push_back(e->covariance(2, 2));
  }
  const Moments a = MeanAndSpread(a_values);
  const Moments b = MeanAndSpread(b_values);
  ForcedEstimate out;
  out.static_value = a.mean;
  out.static_se = StdErrorOverCycles(a, a_var);
  out.rate_value = b.mean;
  out.rate_se = StdErrorOverCycles(b, b_var);
  out.static_spread = RelativeSpread(a);
  out.rate_spread = RelativeSpread(b);
  return out;
}

}  // namespace dynderiv::ident
