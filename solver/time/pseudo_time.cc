#include "solver/time/pseudo_time.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace dynderiv::time {

double RampedCfl(const PseudoTimeControls& c, int iteration) {
  if (c.cfl_ramp_iterations <= 0 || iteration >= c.cfl_ramp_iterations) {
    return c.cfl;
  }
  const double f = static_cast<double>(iteration) / c.cfl_ramp_iterations;
  return c.cfl_start + f * (c.cfl - c.cfl_start);
}

absl::StatusOr<ConvergenceReport> IterateToConvergence(
    PseudoTimeSolver& solver, std::vector<double>& u,
    const PseudoTimeControls& controls, const PhysicalTimeTerms* physical,
    const IterationObserver& observer, const CoupledUpdate& coupled) {
  if (!(controls.cfl > 0.0) || controls.max_iterations < 1 ||
      !(controls.residual_drop > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pseudo-time controls: cfl = ", controls.cfl,
        " (must be > 0), max_iterations = ", controls.max_iterations,
        " (>= 1), residual_drop = ", controls.residual_drop,
        " (> 0); a caller outside spec:: must set each"));
  }
  ConvergenceReport report;
  for (int it = 1; it <= controls.max_iterations; ++it) {
    if (it > 1) {
      solver.SetGoal(
          report.initial_residual * std::pow(10.0, -controls.residual_drop),
          controls.max_iterations - it + 1);
    }
    auto step = solver.Iterate(u, RampedCfl(controls, it - 1), physical);
    if (!step.ok()) {
      return absl::Status(
          step.status().code(),
          absl::StrCat("iteration ", it, ": ", step.status().message()));
    }
    report.iterations = it;
    if (it == 1) {
      report.first_residual = step->residual;
      report.initial_residual =
          std::max(controls.reference_residual, step->residual);
    } else if (physical == nullptr) {
      report.initial_residual =
          std::max(report.initial_residual, step->residual);
    }
    report.final_residual = step->residual;
    report.orders_dropped =
        report.final_residual > 0.0 && report.initial_residual > 0.0
            ? std::log10(report.initial_residual / report.final_residual)
            : (report.final_residual == 0.0 ? 16.0 : 0.0);
    if (observer && !observer(it, step->residual)) break;
    const bool settled = !coupled || coupled();
    // A steady solve's first residual is that of its start: from a uniform
    // flow about a plate aligned with it the density residual is exactly
    // zero (no-slip moves no mass) while the momentum is far from
    // converged.
    const bool started = physical != nullptr || it > 1;
    if (settled && started &&
        (report.orders_dropped >= controls.residual_drop ||
         report.final_residual == 0.0)) {
      report.converged = true;
      break;
    }
  }
  return report;
}

}  // namespace dynderiv::time
