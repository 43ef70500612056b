#include "solver/numerics/arc_length.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "solver/numerics/gauss_legendre.h"

namespace dynderiv::numerics {

ArcLengthTable::ArcLengthTable(std::function<double(double)> speed,
                               std::vector<double> breakpoints,
                               int pieces_per_interval)
    : speed_(std::move(speed)),
      breakpoints_(std::move(breakpoints)),
      pieces_(pieces_per_interval) {
  assert(breakpoints_.size() >= 2);
  arc_ = {0.0};
  for (size_t i = 0; i + 1 < breakpoints_.size(); ++i) {
    arc_.push_back(arc_.back() +
                   Integral(breakpoints_[i], breakpoints_[i + 1]));
  }
}

double ArcLengthTable::Integral(double a, double b) const {
  return CompositeGaussLegendre5(a, b, pieces_, speed_);
}

double ArcLengthTable::ParameterAt(double s) const {
  if (s <= 0.0) return breakpoints_.front();
  if (s >= arc_.back()) return breakpoints_.back();
  const auto it = std::upper_bound(arc_.begin() + 1, arc_.end() - 1, s);
  const size_t i = static_cast<size_t>(it - arc_.begin()) - 1;
  const double t0 = breakpoints_[i], t1 = breakpoints_[i + 1];
  const double target = s - arc_[i];
  double lo = t0, hi = t1;
  double t = t0 + (t1 - t0) * target / (arc_[i + 1] - arc_[i]);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double f = Integral(t0, t) - target;
    if (std::abs(f) <= 1e-15 * arc_.back()) break;
    if (f > 0.0) {
      hi = t;
    } else {
      lo = t;
    }
    double next = t - f / speed_(t);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == t) break;
    t = next;
  }
  return t;
}

}  // namespace dynderiv::numerics
