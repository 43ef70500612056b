#include "solver/ident/forced_methods.h"
#include "solver/ident/harmonic_fit.h"

namespace dynderiv::ident {

absl::StatusOr<ForcedEstimate> PhaseMethod(const ForcedProblem& problem,
                                           const std::string& response) {
  const std::vector<double> t = problem.Inside(problem.t);
  const std::vector<double> y = problem.Inside(problem.responses.at(response));
  absl::StatusOr<HarmonicFit> fit = FitHarmonics(t, y, problem.omega, 1);
  if (!fit.ok()) return fit.status();
  // H = C1 / X1 = |H|·e^{iφ}: |H| is the amplitude ratio, φ the phase lead
  // of the response over the motion.
  const std::complex<double> H = fit->amplitude[0] / problem.x_amplitude;
  const double gain = std::abs(H);
  const double phase = std::arg(H);
  ForcedEstimate out;
  out.static_value = gain * std::cos(phase);
  out.rate_value = gain * std::sin(phase) / problem.omega;

  // Linear propagation from (a_cos, a_sin) with C1 = a_cos − i·a_sin and
  // 1/X1 = p + i·q.
  const std::complex<double> g = 1.0 / problem.x_amplitude;
  Eigen::Matrix2d J;
  J << g.real(), g.imag(), g.imag() / problem.omega, -g.real() / problem.omega;
  const Eigen::Matrix2d cov =
      J * fit->fit.covariance.block<2, 2>(1, 1) * J.transpose();
  out.static_se = std::sqrt(cov(0, 0));
  out.rate_se = std::sqrt(cov(1, 1));
  return out;
}

}  // namespace dynderiv::ident
