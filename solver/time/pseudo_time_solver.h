#ifndef DYNDERIV_SOLVER_TIME_PSEUDO_TIME_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_PSEUDO_TIME_SOLVER_H_

#include <vector>

#include "absl/status/statusor.h"

namespace dynderiv::time {

// The physical-time terms of dual time stepping: dU/dt ≈ (a0·U + a1·Uⁿ +
// a2·Uⁿ⁻¹)/Δt, so BDF2 is (3/2, −2, 1/2) and BDF1 (1, −1, 0).
struct PhysicalTimeTerms {
  double dt = 0.0;
  double a0 = 1.5, a1 = -2.0, a2 = 0.5;
  const std::vector<double>* u_n = nullptr;
  const std::vector<double>* u_nm1 = nullptr;  // unused when a2 == 0
};

struct IterationReport {
  // RMS over the cells of the density residual per unit volume, before
  // the update.
  double residual = 0.0;
  // Cells whose update was scaled down to keep density and pressure
  // positive (0 for solvers that do not limit their update).
  int64_t limited_cells = 0;
  // Krylov iterations of the linear solve (Newton–Krylov only).
  int linear_iterations = 0;
};

// One pseudo-time iteration of R*(U) = R(U) + V·dU/dt = 0 (dual time), or
// of R(U) = 0 (`physical` null, steady): the relaxation scheme behind
// numerics.inner_solver. Implementations: LuSgsSolver (lu_sgs.h),
// LineImplicitSolver (line_implicit_solver.h), NewtonKrylovSolver
// (newton_krylov_solver.h).
class PseudoTimeSolver {
 public:
  virtual ~PseudoTimeSolver() = default;

  // U += ΔU with local pseudo-time steps Δτ = CFL·V/Σλ. FAILED_PRECONDITION
  // naming the cell (i, j, k) and the value when the state handed in, or
  // the update, has a non-finite or non-positive density or pressure.
  virtual absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) = 0;

  // The residual Iterate would report for `u`, without an update (it fills
  // u's ghost cells); a positivity failure as Iterate's.
  virtual absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) = 0;

  // R* of the last Iterate or ResidualNorm (interior cells, FlowBlock::Cell
  // indexing).
  virtual const std::vector<double>& residual() const = 0;

  // A new physical step begins (the grid has moved): a solver that keeps
  // an operator across iterations rebuilds it at the next one.
  virtual void BeginStep() {}

  // What the iteration is asked for, told before each Iterate once it is
  // known: the residual at which it converges and the iterations left,
  // this one included. A solver that can choose between a cheap and a
  // strong method uses it to choose; the others ignore it.
  // The CFL the last Iterate used, where the solver sets its own (0: the
  // one it was given).
  virtual double last_cfl() const { return 0.0; }

  virtual void SetGoal(double target_residual, int iterations_left) {
    (void)target_residual;
    (void)iterations_left;
  }
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_PSEUDO_TIME_SOLVER_H_
