#include "solver/time/cauchy_test.h"

#include <algorithm>
#include <cmath>

namespace dynderiv::time {

CauchyTest::CauchyTest(int window, double tolerance)
    : window_(window), tolerance_(tolerance) {}

void CauchyTest::Begin(std::vector<double> scales) {
  scales_ = std::move(scales);
  recent_.clear();
  relative_change_ = 0.0;
}

bool CauchyTest::Add(const std::vector<double>& values) {
  recent_.push_back(values);
  if (int(recent_.size()) > std::max(window_ + 1, 4)) recent_.pop_front();
  const size_t n = recent_.size();
  const int span = std::min(int(n) - 1, window_);
  bool nan = false, settled = true;
  double change = 0.0;
  for (size_t m = 0; m < scales_.size(); ++m) {
    if (!(scales_[m] > 0.0)) continue;
    double c =
        std::abs(recent_.back()[m] - recent_[n - 1 - span][m]) / scales_[m];
    bool judged = span >= window_;
    if (n >= 4) {
      // Two changes running, each at most half the one before: the output
      // converges at least linearly at ρ ≤ 1/2, and its distance to the
      // limit is d₃·ρ/(1 − ρ) (Aitken's estimate), which needs no window.
      // (Loads that have not moved at all are left to the window.)
      // A Newton iteration's first update moves the loads far, the next
      // ones by orders less: the window alone held every such step 5
      // iterations past that jump.
      const double d1 = std::abs(recent_[n - 3][m] - recent_[n - 4][m]);
      const double d2 = std::abs(recent_[n - 2][m] - recent_[n - 3][m]);
      const double d3 = std::abs(recent_[n - 1][m] - recent_[n - 2][m]);
      if (d1 > 0.0 && d3 <= 0.5 * d2 && d2 <= 0.5 * d1) {
        const double rho = d2 > 0.0 ? d3 / d2 : 0.0;
        c = std::min(c, d3 * rho / (1.0 - rho) / scales_[m]);
        judged = true;
      }
    }
    nan = nan || std::isnan(c);
    settled = settled && judged && c <= tolerance_;
    change = std::max(change, c);
  }
  // NaN loads never settle.
  relative_change_ = nan ? INFINITY : change;
  return settled && !nan;
}

}  // namespace dynderiv::time
