#include "server/job_time_limit.h"

#include <algorithm>
#include <cmath>

#include "solver/spec/resolved_case.h"

namespace dynderiv::server {

double MaxCellIterations(const spec::ResolvedCase& r) {
  const double cells = static_cast<double>(r.flow.grid.grid.CellCount());
  // A rotary case solves twice (±q); an unsteady one starts from a steady
  // solution.
  const int solves = r.plan.kind == spec::MotionKind::kRotary ? 2 : 1;
  const double iterations =
      static_cast<double>(solves) * r.flow.steady.max_iterations +
      static_cast<double>(r.plan.max_steps) * r.flow.max_inner_iterations;
  return cells * iterations;
}

int JobTimeLimitMinutes(double cell_iterations, int cpus,
                        const TimeLimitPolicy& p) {
  const double seconds = cell_iterations * p.seconds_per_cell_iteration *
                         p.safety_factor / std::max(1, cpus);
  const double minutes = std::ceil(seconds / 60.0);
  return static_cast<int>(
      std::clamp<double>(minutes, p.min_minutes, p.max_minutes));
}

}  // namespace dynderiv::server
