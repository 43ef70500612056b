#include "solver/run/run_history.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  const std::vector<double>* converged =
      history_.Has(channel::kInnerConverged) &&
              history_.Channel(channel::kInnerConverged).size() == drops.size()
          ? &history_.Channel(channel::kInnerConverged)
          : nullptr;
  const std::vector<double>* changes =
      converged != nullptr && history_.Has(channel::kLoadChange) &&
              history_.Channel(channel::kLoadChange).size() == drops.size()
          ? &history_.Channel(channel::kLoadChange)
          : nullptr;
  capped.steps = drops.empty() ? 0 : int(drops.size()) - 1;
  capped.worst_drop = INFINITY;
  for (size_t n = 1; n < drops.size(); ++n) {
    if (converged ? (*converged)[n] == 0.0 : drops[n] < target) {
      if (changes != nullptr) {
        capped.worst_load_change =
            std::max(capped.worst_load_change, (*changes)[n]);
      }
      ++capped.count;
      capped.worst_drop = std::min(capped.worst_drop, drops[n]);
    }
  }
  return capped;
}

double RunHistory::AmplitudeOf(absl::string_view name,
                               int steps_per_cycle) const {
  if (!history_.Has(name)) return 0.0;
  const std::vector<double>& v = history_.Channel(name);
  if (v.size() < 2) return 0.0;
  const size_t first =
      steps_per_cycle > 0 && v.size() > size_t(steps_per_cycle) + 1
          ? v.size() - size_t(steps_per_cycle) - 1
          : 0;
  const auto [lo, hi] = std::minmax_element(v.begin() + first, v.end());
  double amplitude = 0.5 * (*hi - *lo);
  if (steps_per_cycle > 0) {
    amplitude =
        std::max(amplitude, std::abs(v.back() - v[v.size() - 2]) *
                                steps_per_cycle / (2.0 * std::numbers::pi));
  } else {
    amplitude = std::max(amplitude, std::abs(v.front()));
  }
  return amplitude;
}

double RunHistory::ResidualFloor(int steps_per_cycle) const {
  if (!history_.Has(channel::kInitialResidual)) return 0.0;
  const std::vector<double>& v = history_.Channel(channel::kInitialResidual);
  size_t first = 2;
  if (steps_per_cycle > 0 && v.size() > size_t(steps_per_cycle)) {
    first = std::max(first, v.size() - size_t(steps_per_cycle));
  }
  double floor = 0.0;
  for (size_t n = first; n < v.size(); ++n) floor = std::max(floor, v[n]);
  return floor;
}

}  // namespace dynderiv::run
