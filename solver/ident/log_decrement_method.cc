#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "solver/ident/free_methods.h"
#include "solver/ident/least_squares.h"

namespace dynderiv::ident {
namespace {

struct Extremum {
  double time = 0.0;
  double value = 0.0;
};

// Refines a sampled extremum near index `center` by a least-squares
// polynomial (degree 6, or 4 or 2 when few samples) over the samples within
// ±half_width, then
// Newton on its derivative. Returns false when the window leaves the record
// (the release point is not a free extremum) or the fit fails.
bool RefineExtremum(const FreeProblem& p, size_t center, double half_width,
                    Extremum& out) {
  const std::vector<double>& t = p.tau;
  const double tc = t[center];
  if (tc - half_width < t.front() || tc + half_width > t.back()) return false;
  const auto lo = std::lower_bound(t.begin(), t.end(), tc - half_width);
  const auto hi = std::upper_bound(t.begin(), t.end(), tc + half_width);
  const Eigen::Index n = hi - lo;
  const int degree = n >= 15 ? 6 : n >= 9 ? 4 : 2;
  if (n < degree + 2) return false;
  Eigen::MatrixXd A(n, degree + 1);
  Eigen::VectorXd y(n);
  const size_t first = static_cast<size_t>(lo - t.begin());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = (t[first + i] - tc) / half_width;
    for (int d = 0; d <= degree; ++d) A(i, d) = std::pow(x, d);
    y(i) = p.theta[first + i];
  }
  absl::StatusOr<LinearFit> fit = FitLeastSquares(A, y, "extremum fit");
  if (!fit.ok()) return false;
  const Eigen::VectorXd& c = fit->coef;
  double x = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    double d1 = 0.0, d2 = 0.0;
    for (int d = 1; d <= degree; ++d) d1 += d * c(d) * std::pow(x, d - 1);
    for (int d = 2; d <= degree; ++d)
      d2 += d * (d - 1) * c(d) * std::pow(x, d - 2);
    if (d2 == 0.0) return false;
    const double dx = d1 / d2;
    x -= dx;
    if (std::abs(x) > 1.0) return false;
    if (std::abs(dx) < 1e-15) break;
  }
  out.time = tc + x * half_width;
  out.value = 0.0;
  for (int d = 0; d <= degree; ++d) out.value += c(d) * std::pow(x, d);
  return true;
}

// One extremum per half period: starting half a period after the previous
// one, the sample farthest from the equilibrium within the next half period
// window of length π/ν, refined. Stops once the amplitude sinks to within
// five noise standard deviations.
std::vector<Extremum> FindExtrema(const FreeProblem& p, double half_period) {
  std::vector<Extremum> extrema;
  const std::vector<double>& t = p.tau;
  const double e = p.equilibrium;
  const double floor = 5.0 * p.noise_sigma;
  double search = t.front();
  while (search + half_period <= t.back()) {
    const auto lo = std::lower_bound(t.begin(), t.end(), search);
    const auto hi = std::upper_bound(t.begin(), t.end(), search + half_period);
    size_t best = static_cast<size_t>(lo - t.begin());
    for (auto it = lo; it != hi; ++it) {
      const size_t j = static_cast<size_t>(it - t.begin());
      if (std::abs(p.theta[j] - e) > std::abs(p.theta[best] - e)) best = j;
    }
    if (std::abs(p.theta[best] - e) <= floor) break;
    Extremum x;
    if (RefineExtremum(p, best, 0.25 * half_period, x)) {
      extrema.push_back(x);
      search = x.time + 0.5 * half_period;
    } else {
      search = t[best] + 0.5 * half_period;
    }
  }
  return extrema;
}

}  // namespace

absl::StatusOr<FreeEstimate> LogDecrementMethod(const FreeProblem& problem) {
  const ModalRoots& seed = problem.regression.roots;
  if (seed.regime != DampingRegime::kOscillatory) {
    return absl::FailedPreconditionError(absl::StrCat(
        "logdec needs an oscillating response; this one is ",
        DampingRegimeName(seed.regime), " (use fit or regression)"));
  }
  const std::vector<Extremum> extrema =
      FindExtrema(problem, std::numbers::pi / seed.nu);
  if (extrema.size() < 3) {
    return absl::InvalidArgumentError(absl::StrCat(
        "logdec found ", extrema.size(),
        " interior extrema; at least 3 (one whole oscillation) are needed"));
  }

  // Equilibrium from successive triples: (p1 − e)² = (p0 − e)(p2 − e).
  double e_sum = 0.0, w_sum = 0.0;
  for (size_t i = 0; i + 2 < extrema.size(); ++i) {
    const double p0 = extrema[i].value, p1 = extrema[i + 1].value,
                 p2 = extrema[i + 2].value;
    const double denominator = p0 + p2 - 2.0 * p1;
    const double w = denominator * denominator;
    if (w == 0.0) continue;
    e_sum += w * (p0 * p2 - p1 * p1) / denominator;
    w_sum += w;
  }
  const double equilibrium = w_sum > 0.0 ? e_sum / w_sum : problem.equilibrium;

  // ln|θ_n − θ_eq| = c + λ·t_n, weighted by amplitude (σ_ln ∝ 1/amplitude),
  // and t_n = t_0 + n·π/ν.
  const Eigen::Index m = static_cast<Eigen::Index>(extrema.size());
  Eigen::MatrixXd A(m, 2), B(m, 2);
  Eigen::VectorXd ya(m), yb(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double amplitude = std::abs(extrema[i].value - equilibrium);
    if (!(amplitude > 0.0)) {
      return absl::InvalidArgumentError(
          "logdec: an extremum lies on the equilibrium; the response is too "
          "noisy for the log decrement");
    }
    A.row(i) << amplitude, amplitude * extrema[i].time;
    ya(i) = amplitude * std::log(amplitude);
    B.row(i) << 1.0, static_cast<double>(i);
    yb(i) = extrema[i].time;
  }
  absl::StatusOr<LinearFit> decay = FitLeastSquares(A, ya, "logdec decay");
  if (!decay.ok()) return decay.status();
  absl::StatusOr<LinearFit> spacing = FitLeastSquares(B, yb, "logdec spacing");
  if (!spacing.ok()) return spacing.status();

  ModalRoots roots;
  roots.regime = DampingRegime::kOscillatory;
  roots.lambda = decay->coef(1);
  const double half = spacing->coef(1);
  roots.nu = std::numbers::pi / half;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  cov(0, 0) = decay->covariance(1, 1);
  const double dnu = std::numbers::pi / (half * half);
  cov(1, 1) = dnu * dnu * spacing->covariance(1, 1);
  FreeEstimate out;
  DerivativesFromRoots(problem, roots, cov, out);
  out.cycles = static_cast<int>((extrema.size() - 1) / 2);
  return out;
}

}  // namespace dynderiv::ident
