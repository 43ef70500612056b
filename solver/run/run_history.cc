#include "solver/run/run_history.h"

#include <algorithm>
#include <cmath>

#include "solver/run/history_channels.h"

namespace dynderiv::run {

double RunHistory::Mean(absl::string_view name, double lo, double hi) const {
  const std::vector<double>& t = history_.time();
  const std::vector<double>& v = history_.Channel(name);
  // Times are multiples of the step: a relative slack keeps the window's
  // endpoints on the side they belong to despite rounding.
  const double eps = t.size() > 1 ? 1e-9 * (t[1] - t[0]) : 0.0;
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] > lo + eps && t[i] <= hi + eps) {
      sum += v[i];
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

RunHistory::CappedSteps RunHistory::StepsShortOf(double target) const {
  CappedSteps capped;
  if (!history_.Has(channel::kResidualDrop)) return capped;
  const std::vector<double>& drops = history_.Channel(channel::kResidualDrop);
  capped.steps = drops.empty() ? 0 : int(drops.size()) - 1;
  capped.worst_drop = INFINITY;
  for (size_t n = 1; n < drops.size(); ++n) {
    if (drops[n] < target) {
      ++capped.count;
      capped.worst_drop = std::min(capped.worst_drop, drops[n]);
    }
  }
  return capped;
}

}  // namespace dynderiv::run
