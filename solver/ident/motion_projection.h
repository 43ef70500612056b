#ifndef DYNDERIV_SOLVER_IDENT_MOTION_PROJECTION_H_
#define DYNDERIV_SOLVER_IDENT_MOTION_PROJECTION_H_

#include <Eigen/Dense>

#include "absl/status/statusor.h"
#include "solver/ident/forced_methods.h"

namespace dynderiv::ident {

// Solves W·(Φ·θ) = W·y for θ = (C0, A, B) where the three rows of W are
// linear functionals on the samples (quadrature or Fourier weights) and the
// columns of Φ are (1, Δx, ẋ). Because the same functionals act on the
// response and on the regressors, an exactly linear response is recovered
// exactly whatever the quadrature error. Covariance σ²·M⁻¹·W·Wᵀ·M⁻ᵀ with
// M = W·Φ, for white noise of standard deviation sigma.
struct ProjectionEstimate {
  Eigen::Vector3d theta;
  Eigen::Matrix3d covariance;
};

absl::StatusOr<ProjectionEstimate> SolveMotionProjection(
    const Eigen::MatrixXd& W, const Eigen::MatrixXd& basis,
    const Eigen::VectorXd& y, double sigma);

// The same with the functionals already applied: M = W·Φ, b = W·y and
// gram = W·Wᵀ (for methods that evaluate W·f by a fast transform).
absl::StatusOr<ProjectionEstimate> SolveProjectionSystem(
    const Eigen::Matrix3d& M, const Eigen::Vector3d& b,
    const Eigen::Matrix3d& gram, double sigma);

// The static (A) and rate (B) parts of a projection with their standard
// errors.
ForcedEstimate ToForcedEstimate(const ProjectionEstimate& e);

// (1, Δx, ẋ) as an n×3 matrix.
Eigen::MatrixXd MotionBasis(const std::vector<double>& dx,
                            const std::vector<double>& rate);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_MOTION_PROJECTION_H_
