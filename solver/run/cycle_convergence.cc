#include "solver/run/cycle_convergence.h"

#include <algorithm>
#include <cmath>

namespace dynderiv::run {

double RelativeChange(const std::vector<double>& after,
                      const std::vector<double>& before) {
  if (after.size() != before.size() || after.empty()) return INFINITY;
  double scale = 0.0;
  for (double v : before) scale = std::max(scale, std::abs(v));
  double change = 0.0;
  for (size_t i = 0; i < after.size(); ++i) {
    const double denominator =
        std::max({std::abs(before[i]), 0.01 * scale, 1e-12});
    change = std::max(change, std::abs(after[i] - before[i]) / denominator);
  }
  return change;
}

bool CycleConvergence::Add(const std::vector<double>& values) {
  const bool comparable = state_.cycles_identified > 0;
  state_.converged =
      comparable && RelativeChange(values, state_.last_values) < tolerance_;
  state_.last_values = values;
  ++state_.cycles_identified;
  return state_.converged;
}

}  // namespace dynderiv::run
