#include "solver/ident/motion_projection.h"

#include <cmath>

namespace dynderiv::ident {

absl::StatusOr<ProjectionEstimate> SolveMotionProjection(
    const Eigen::MatrixXd& W, const Eigen::MatrixXd& basis,
    const Eigen::VectorXd& y, double sigma) {
  return SolveProjectionSystem(W * basis, W * y, W * W.transpose(), sigma);
}

absl::StatusOr<ProjectionEstimate> SolveProjectionSystem(
    const Eigen::Matrix3d& M, const Eigen::Vector3d& b,
    const Eigen::Matrix3d& gram, double sigma) {
  Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
  if (!lu.isInvertible()) {
    return absl::InvalidArgumentError(
        "the motion regressors are degenerate over the window (zero "
        "amplitude or frequency?)");
  }
  ProjectionEstimate e;
  e.theta = lu.solve(b);
  const Eigen::Matrix3d Minv = lu.inverse();
  e.covariance = sigma * sigma * Minv * gram * Minv.transpose();
  return e;
}

ForcedEstimate ToForcedEstimate(const ProjectionEstimate& e) {
  ForcedEstimate out;
  out.static_value = e.theta(1);
  out.static_se = std::sqrt(e.covariance(1, 1));
  out.rate_value = e.theta(2);
  out.rate_se = std::sqrt(e.covariance(2, 2));
  return out;
}

Eigen::MatrixXd MotionBasis(const std::vector<double>& dx,
                            const std::vector<double>& rate) {
  const Eigen::Index n = static_cast<Eigen::Index>(dx.size());
  Eigen::MatrixXd basis(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) basis.row(i) << 1.0, dx[i], rate[i];
  return basis;
}

}  // namespace dynderiv::ident
