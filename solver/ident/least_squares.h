#ifndef DYNDERIV_SOLVER_IDENT_LEAST_SQUARES_H_
#define DYNDERIV_SOLVER_IDENT_LEAST_SQUARES_H_

#include <Eigen/Dense>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

// Ordinary least squares y ≈ A·coef solved by column-pivoted Householder QR on
// column-equilibrated A (never the normal equations), with the classical
// covariance σ²·(AᵀA)⁻¹ formed from R, σ² = RSS / (rows − cols).
struct LinearFit {
  Eigen::VectorXd coef;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd residual;
  double sigma = 0.0;  // residual standard deviation
  int dof = 0;         // rows − cols

  double StdError(int i) const { return std::sqrt(covariance(i, i)); }
};

// REQUIRES: A.rows() == y.size().
// Fails when there are not more rows than columns or when the columns are
// linearly dependent (rank-deficient regression); `what` names the problem
// in the message.
absl::StatusOr<LinearFit> FitLeastSquares(const Eigen::MatrixXd& A,
                                          const Eigen::VectorXd& y,
                                          absl::string_view what);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_LEAST_SQUARES_H_
