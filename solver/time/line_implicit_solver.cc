#include "solver/time/line_implicit_solver.h"

#include "solver/status/status_macros.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

LineImplicitSolver::LineImplicitSolver(flow::ResidualEvaluator& residual,
                                       const LineRelaxationOptions& options)
    : residual_(residual),
      block_(residual.block()),
      options_(options),
      relaxation_(residual, options.sweeps, options.plane_order) {
  r_.assign(size_t(flow::kVars * block_.StoredCells()), 0.0);
  rhs_.assign(r_.size(), 0.0);
  du_.assign(r_.size(), 0.0);
}

absl::StatusOr<IterationReport> LineImplicitSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  IterationReport report;
  ASSIGN_OR_RETURN(report.residual, ResidualNorm(u, physical));
  // A new physical step, a new CFL or the interval: the operator and the
  // factored lines are rebuilt; in between they are reused (chord
  // iterations), which costs almost no convergence in dual time, where
  // the state changes little within a step.
  if (since_refresh_ < 0 || cfl != factored_cfl_ ||
      since_refresh_ >= options_.refresh_interval) {
    relaxation_.Factor(u, cfl, physical);
    since_refresh_ = 0;
    factored_cfl_ = cfl;
  }
  ++since_refresh_;
  for (size_t n = 0; n < r_.size(); ++n) rhs_[n] = -r_[n];
  relaxation_.Solve(rhs_, du_);
  report.limited_cells = ApplyLimitedUpdate(block_, residual_.gas(), du_,
                                            options_.max_relative_change, u);
  RETURN_IF_ERROR(CheckPositivity(block_, residual_.gas(), u));
  return report;
}

size_t LineImplicitSolver::MemoryBytes() const {
  return relaxation_.MemoryBytes() +
         (r_.capacity() + rhs_.capacity() + du_.capacity()) * sizeof(double);
}

}  // namespace dynderiv::time
