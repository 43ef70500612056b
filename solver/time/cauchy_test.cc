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
  if (int(recent_.size()) > window_ + 1) recent_.pop_front();
  bool tested = false, nan = false;
  double change = 0.0;
  for (size_t m = 0; m < scales_.size(); ++m) {
    if (!(scales_[m] > 0.0)) continue;
    tested = true;
    const double c =
        std::abs(recent_.back()[m] - recent_.front()[m]) / scales_[m];
    nan = nan || std::isnan(c);
    change = std::max(change, c);
  }
  // NaN loads never settle.
  relative_change_ = nan ? INFINITY : change;
  return relative_change_ <= tolerance_ &&
         (!tested || int(recent_.size()) > window_);
}

}  // namespace dynderiv::time
