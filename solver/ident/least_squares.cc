#include "solver/ident/least_squares.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

absl::StatusOr<LinearFit> FitLeastSquares(const Eigen::MatrixXd& A,
                                          const Eigen::VectorXd& y,
                                          absl::string_view what) {
  const Eigen::Index rows = A.rows();
  const Eigen::Index cols = A.cols();
  if (rows <= cols) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": ", rows, " samples for ", cols,
                     " unknowns; more samples than unknowns are needed"));
  }
  // Equilibrate so that the rank decision and R are scale-free.
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < cols; ++j) {
    if (!(scale(j) > 0.0) || !std::isfinite(scale(j))) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": regressor ", j, " is zero or not finite"));
    }
  }
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(As);
  qr.setThreshold(1e-11);
  if (qr.rank() < cols) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, ": the regressors are linearly dependent (rank ", qr.rank(),
        " of ", cols, "); the motion does not excite every term"));
  }
  LinearFit fit;
  const Eigen::VectorXd coef_scaled = qr.solve(y);
  fit.coef = coef_scaled.cwiseQuotient(scale);
  fit.residual = y - A * fit.coef;
  fit.dof = static_cast<int>(rows - cols);
  fit.sigma = std::sqrt(fit.residual.squaredNorm() / fit.dof);

  // (AsᵀAs)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ.
  const Eigen::MatrixXd R =
      qr.matrixR().topLeftCorner(cols, cols).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(
      Eigen::MatrixXd::Identity(cols, cols));
  const Eigen::MatrixXd inner = Rinv * Rinv.transpose();
  const auto& P = qr.colsPermutation();
  const Eigen::MatrixXd unscaled_inv = P * inner * P.transpose();
  const Eigen::MatrixXd s_inv = scale.cwiseInverse().asDiagonal();
  fit.covariance = fit.sigma * fit.sigma * s_inv * unscaled_inv * s_inv;
  return fit;
}

}  // namespace dynderiv::ident
