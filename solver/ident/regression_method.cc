#include "solver/ident/forced_methods.h"
#include "solver/ident/least_squares.h"
#include "solver/ident/motion_projection.h"

namespace dynderiv::ident {

absl::StatusOr<ForcedEstimate> RegressionMethod(const ForcedProblem& problem,
                                                const std::string& response) {
  const std::vector<double> y = problem.Inside(problem.responses.at(response));
  const Eigen::MatrixXd A = MotionBasis(problem.Inside(problem.dx_measured),
                                        problem.Inside(problem.rate_measured));
  absl::StatusOr<LinearFit> fit =
      FitLeastSquares(A, Eigen::Map<const Eigen::VectorXd>(y.data(), A.rows()),
                      "regression on (1, alpha, rate)");
  if (!fit.ok()) return fit.status();
  ForcedEstimate out;
  out.static_value = fit->coef(1);
  out.static_se = fit->StdError(1);
  out.rate_value = fit->coef(2);
  out.rate_se = fit->StdError(2);
  return out;
}

}  // namespace dynderiv::ident
