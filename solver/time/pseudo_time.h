#ifndef DYNDERIV_SOLVER_TIME_PSEUDO_TIME_H_
#define DYNDERIV_SOLVER_TIME_PSEUDO_TIME_H_

#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// Pseudo-time iteration controls (numerics.cfl, cfl_start,
// cfl_ramp_iterations, and the iteration cap and residual drop). There are
// no defaults: spec/case_defaults.cc is the one place a case default is
// written, and spec:: fills every field from the resolved case; other
// callers (tests, benchmarks) set them.
// REQUIRES: cfl > 0, max_iterations >= 1, residual_drop > 0 (checked by
// IterateToConvergence); cfl_ramp_iterations 0 means no ramp.
struct PseudoTimeControls {
  double cfl = 0.0;
  double cfl_start = 0.0;
  int cfl_ramp_iterations = 0;
  int max_iterations = 0;
  // Stop when the residual has fallen this many orders below the first
  // iteration's or `reference_residual`, whichever is larger (a dual-time
  // step measures from the residual of Uⁿ, whatever state it starts from,
  // and from at least the largest of those over the last cycle). A steady
  // solve (no physical-time terms) measures from the largest residual so
  // far: a flat plate aligned with the flow starts from a freestream whose
  // density residual is round-off (no-slip moves no mass), and a drop from
  // that would be met by the residual's own growth.
  double residual_drop = 0.0;
  double reference_residual = 0.0;
};

struct ConvergenceReport {
  int iterations = 0;
  // The residual the drop is measured from (the first iteration's, or the
  // controls' reference where larger; steady: the largest so far).
  double initial_residual = 0.0;
  double first_residual = 0.0;  // the first iteration's
  double final_residual = 0.0;
  // log10(initial / final).
  double orders_dropped = 0.0;
  bool converged = false;
};

// Called after every iteration with its number (from 1) and residual; an
// observer may stop the iteration by returning false (a cancel request).
using IterationObserver = std::function<bool(int iteration, double residual)>;

// Called after every iteration of a coupled problem (the structure of a
// free motion): it updates the coupled unknowns from the latest flow and
// returns true once they have stopped changing. The iteration converges
// only when the flow residual has dropped and this returns true.
using CoupledUpdate = std::function<bool()>;

// CFL ramped linearly from cfl_start to cfl over the ramp iterations.
double RampedCfl(const PseudoTimeControls& controls, int iteration);

// Iterates the pseudo-time solver until the residual drop or the cap (steady
// problems with `physical` null, or the inner iterations of one dual-time
// step). A positivity failure comes back with the iteration number added.
absl::StatusOr<ConvergenceReport> IterateToConvergence(
    PseudoTimeSolver& solver, std::vector<double>& u,
    const PseudoTimeControls& controls, const PhysicalTimeTerms* physical,
    const IterationObserver& observer = nullptr,
    const CoupledUpdate& coupled = nullptr);

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_PSEUDO_TIME_H_
