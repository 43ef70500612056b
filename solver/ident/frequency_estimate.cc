#include "solver/ident/frequency_estimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "solver/ident/harmonic_fit.h"
#include "solver/ident/least_squares.h"

namespace dynderiv::ident {
namespace {

// Times of upward crossings of the mean, interpolated linearly; a crossing
// counts only after the signal has been below mean − band, so noise near the
// mean does not add crossings.
std::vector<double> UpwardCrossings(std::span<const double> t,
                                    std::span<const double> x) {
  const double n = static_cast<double>(x.size());
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double band = 0.2 * std::sqrt(var / n);
  std::vector<double> crossings;
  bool armed = false;
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] - mean < -band) armed = true;
    if (armed && x[i - 1] < mean && x[i] >= mean) {
      const double f = (mean - x[i - 1]) / (x[i] - x[i - 1]);
      crossings.push_back(t[i - 1] + f * (t[i] - t[i - 1]));
      armed = false;
    }
  }
  return crossings;
}

}  // namespace

absl::StatusOr<double> EstimateFrequency(std::span<const double> t,
                                         std::span<const double> x,
                                         absl::string_view channel) {
  const std::vector<double> crossings = UpwardCrossings(t, x);
  if (crossings.size() < 3) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cannot estimate the frequency from column '", channel, "': it has ",
        crossings.size(),
        " upward mean crossings, at least 3 (two whole cycles) are needed; "
        "give the reduced frequency (--k) instead"));
  }
  const double period = (crossings.back() - crossings.front()) /
                        static_cast<double>(crossings.size() - 1);
  double omega = 2.0 * std::numbers::pi / period;

  // Gauss–Newton on x ≈ m + a·cos ωτ + b·sin ωτ, τ = t − t_mid.
  const double t_mid = 0.5 * (t.front() + t.back());
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  std::vector<double> tau(t.size());
  for (size_t i = 0; i < t.size(); ++i) tau[i] = t[i] - t_mid;
  for (int iteration = 0; iteration < 30; ++iteration) {
    absl::StatusOr<HarmonicFit> fit = FitHarmonics(tau, x, omega, 1);
    if (!fit.ok()) return fit.status();
    const double a = std::real(fit->amplitude[0]);
    const double b = -std::imag(fit->amplitude[0]);
    Eigen::MatrixXd J(n, 4);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = std::cos(omega * tau[i]);
      const double s = std::sin(omega * tau[i]);
      J.row(i) << 1.0, c, s, tau[i] * (-a * s + b * c);
      r(i) = x[i] - (fit->mean + a * c + b * s);
    }
    absl::StatusOr<LinearFit> step = FitLeastSquares(J, r, "frequency fit");
    if (!step.ok()) return step.status();
    const double d_omega = step->coef(3);
    // Keep each step inside the main lobe of the crossing estimate.
    const double limit = 0.1 * omega;
    omega += std::clamp(d_omega, -limit, limit);
    if (std::abs(d_omega) < 1e-14 * omega) break;
  }
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot estimate the frequency from column '", channel,
                     "'; give the reduced frequency (--k)"));
  }
  return omega;
}

}  // namespace dynderiv::ident
