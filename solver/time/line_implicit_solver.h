#ifndef DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_

#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/residual.h"
#include "solver/time/line_relaxation.h"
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
  // numerics.line_order "planes": the lines plane by plane (line_relaxation.h)
  // instead of in colours.
  bool plane_order = false;
};

// Line-implicit pseudo-time iteration: each iteration solves
//   [(V/Δτ + a0·V/Δt)·I + ∂R₁/∂U]·ΔU = −R*(U)
// approximately by the line relaxation (line_relaxation.h) of the
// first-order operator. R* is the full second-order residual, so a
// converged iteration is the second-order solution (defect correction).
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

  int line_direction() const { return relaxation_.line_direction(); }
  // Its relaxation, factored by the last Iterate that refreshed it.
  LineRelaxation& relaxation() { return relaxation_; }
  int colours() const { return relaxation_.colours(); }
  // Bytes held for the operator, the factored lines and the vectors.
  size_t MemoryBytes() const;

 private:
  flow::ResidualEvaluator& residual_;
  const flow::FlowBlock& block_;
  LineRelaxationOptions options_;
  LineRelaxation relaxation_;
  std::vector<double> r_, rhs_, du_;
  // Iterations since the operator was linearized (−1: at the next one).
  int since_refresh_ = -1;
  double factored_cfl_ = 0.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_LINE_IMPLICIT_SOLVER_H_
