#ifndef DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/implicit_operator.h"
#include "solver/flow/residual.h"
#include "solver/time/pseudo_time_solver.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

// numerics.line_sweeps and the update limit. No defaults (the case
// defaults are in spec/case_defaults.cc).
// REQUIRES: sweeps >= 1; refresh_interval >= 1;
// 0 < max_relative_change <= 1.
struct LineRelaxationOptions {
  // Symmetric Gauss–Seidel sweeps over the lines per iteration.
  int sweeps = 0;
  // Iterations an implicit operator is used for before it is linearized
  // and factored again (numerics.operator_refresh); every physical step
  // and every change of CFL starts with a fresh one, so a restart from a
  // checkpoint repeats the same iterations bit for bit.
  int refresh_interval = 0;
  // Largest relative change of density and pressure a cell may take in one
  // iteration; a larger update of that cell is scaled down to it.
  double max_relative_change = 0.0;
};

// Block line-implicit relaxation (the line Gauss–Seidel of DPLR: Wright,
// Candler & Bose, AIAA J. 36(9), 1998) of the first-order implicit operator
//   [(V/Δτ + a0·V/Δt)·I + ∂R₁/∂U]·ΔU = −R*(U)
// with the local Δτ = CFL·V/Σλ of LU-SGS: along every grid line normal to
// the wall the 5×5 block-tridiagonal system is solved exactly (block
// Thomas), so the stiff wall-normal coupling of clustered grids costs
// nothing in convergence; the couplings between lines are relaxed by
// symmetric Gauss–Seidel sweeps. R* is the full second-order residual, so
// a converged iteration is the second-order solution (defect correction).
//
// Lines are coloured so that no two lines of a colour touch (periodic seams
// included): a colour's lines are solved in parallel, the colours in order
// forward and back, so a sweep synchronizes the threads twice per colour
// (2–4 colours) and the result is bit for bit the same for any number of
// threads. The line direction is the one normal to the first wall patch
// (k for every generated grid), k when there is no wall.
class LineImplicitSolver : public PseudoTimeSolver {
 public:
  // REQUIRES: `residual` outlives this; options as documented.
  LineImplicitSolver(flow::ResidualEvaluator& residual,
                     const LineRelaxationOptions& options);

  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  void BeginStep() override { since_refresh_ = -1; }
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override {
    return EvaluateDualTimeResidual(residual_, physical, u, r_);
  }
  const std::vector<double>& residual() const override { return r_; }

  int line_direction() const { return d_; }
  int colours() const { return static_cast<int>(colour_lines_.size()); }
  // Bytes held for the operator and the factored lines.
  size_t MemoryBytes() const;

 private:
  void FactorLine(int line, double cfl, const PhysicalTimeTerms* physical);
  void SolveLine(int line);
  int64_t LimitAndApply(std::vector<double>& u);
  // Cell m of `line` (FlowBlock::Cell index).
  int64_t CellOf(int line, int m) const {
    return line_start_[line] + m * block_.Stride(d_);
  }

  flow::ResidualEvaluator& residual_;
  const flow::FlowBlock& block_;
  LineRelaxationOptions options_;
  flow::ImplicitOperator operator_;
  int d_ = 2;          // along the lines
  int t_[2] = {0, 1};  // across them
  int n_ = 0;          // cells per line
  std::vector<int64_t> line_start_;
  std::vector<std::array<int, 3>> line_ijk_;  // (i, j, k) of cell 0
  std::vector<std::vector<int>> colour_lines_;
  // (D − L·D⁻¹·U)⁻¹ of every cell, line by line.
  std::vector<flow::FluxJacobian> inverse_;
  std::vector<double> r_, du_;
  // Iterations since the operator was linearized (−1: at the next one).
  int since_refresh_ = -1;
  double factored_cfl_ = 0.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_
