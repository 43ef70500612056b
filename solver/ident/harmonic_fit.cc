#include "solver/ident/harmonic_fit.h"

#include <cmath>

namespace dynderiv::ident {

absl::StatusOr<HarmonicFit> FitHarmonics(std::span<const double> t,
                                         std::span<const double> y,
                                         double omega, int harmonics) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd A(n, 1 + 2 * harmonics);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    for (Eigen::Index h = 1; h <= harmonics; ++h) {
      A(i, 2 * h - 1) = std::cos(static_cast<double>(h) * omega * t[i]);
      A(i, 2 * h) = std::sin(static_cast<double>(h) * omega * t[i]);
    }
    b(i) = y[i];
  }
  absl::StatusOr<LinearFit> fit = FitLeastSquares(A, b, "harmonic fit");
  if (!fit.ok()) return fit.status();
  HarmonicFit out;
  out.mean = fit->coef(0);
  for (Eigen::Index h = 1; h <= harmonics; ++h) {
    out.amplitude.emplace_back(fit->coef(2 * h - 1), -fit->coef(2 * h));
  }
  out.fit = *std::move(fit);
  return out;
}

}  // namespace dynderiv::ident
