#include "solver/ident/forced_methods.h"
#include "solver/ident/fourier_weights.h"
#include "solver/ident/motion_projection.h"

namespace dynderiv::ident {

absl::StatusOr<ForcedEstimate> FourierMethod(const ForcedProblem& problem,
                                             const std::string& response) {
  const std::vector<double>& y = problem.responses.at(response);
  const std::vector<std::complex<double>> w0 =
      FourierWeights(problem.t, problem.window_start, problem.window_end, 0.0);
  const std::vector<std::complex<double>> w1 = FourierWeights(
      problem.t, problem.window_start, problem.window_end, problem.omega);
  const Eigen::Index n = static_cast<Eigen::Index>(y.size());
  Eigen::MatrixXd W(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    W.col(i) << std::real(w0[i]), std::real(w1[i]), std::imag(w1[i]);
  }
  absl::StatusOr<ProjectionEstimate> e = SolveMotionProjection(
      W, MotionBasis(problem.dx_model, problem.rate_model),
      Eigen::Map<const Eigen::VectorXd>(y.data(), n),
      problem.noise_sigma.at(response));
  if (!e.ok()) return e.status();
  ForcedEstimate out = ToForcedEstimate(*e);
  return out;
}

}  // namespace dynderiv::ident
