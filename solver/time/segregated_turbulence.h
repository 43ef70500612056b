#ifndef DYNDERIV_SOLVER_TIME_SEGREGATED_TURBULENCE_H_
#define DYNDERIV_SOLVER_TIME_SEGREGATED_TURBULENCE_H_

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/residual.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// RANS solved loosely coupled, as SU2, CFL3D and FUN3D do by default: each
// pseudo-time iteration first updates the flow with the eddy viscosity
// frozen (by any of the flow's solvers), then ν̃ with the flow frozen at
// its new state, by one implicit step of its own scalar equation,
//   [(V/Δτ + a0·V/Δt) + ∂R_ν̃/∂ν̃]·Δν̃ = −R*_ν̃,
// with Δτ the flow's local pseudo-time step at the same CFL and the
// approximate Jacobian of SpalartAllmaras::Evaluate (upwind convection,
// thin-layer diffusion, the destruction's diagonal), solved by red–black
// Gauss–Seidel over the grid lines of k, each line exactly (the Thomas
// algorithm), so the result does not depend on the number of threads.
//
// The iteration's convergence is the flow's (its density residual); the
// turbulence residual is reported beside it.
// Approximately solves [diagonal + couplings]·Δ = −r for the turbulence
// model's last Evaluate (its LowToHigh/HighToLow couplings; `diagonal` and
// `r` per interior cell, interior order) by `sweeps` red–black passes of
// line Gauss–Seidel, each line of k exact (the Thomas algorithm). Δ starts
// from `delta` as given. The result does not depend on the thread count.
void RelaxTurbulenceLines(const flow::FlowBlock& block,
                          const flow::SpalartAllmaras& model,
                          const std::vector<double>& diagonal,
                          const std::vector<double>& r, int sweeps,
                          std::vector<double>& delta);

class SegregatedTurbulenceSolver : public PseudoTimeSolver {
 public:
  // Sweeps (red then black) of the line Gauss–Seidel per iteration.
  static constexpr int kSweeps = 2;

  // REQUIRES: `residual` outlives this and has a turbulence model.
  SegregatedTurbulenceSolver(std::unique_ptr<PseudoTimeSolver> flow,
                             flow::ResidualEvaluator& residual);

  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override {
    return flow_->ResidualNorm(u, physical);
  }
  const std::vector<double>& residual() const override {
    return flow_->residual();
  }
  void BeginStep() override { flow_->BeginStep(); }
  void SetGoal(double target_residual, int iterations_left) override {
    flow_->SetGoal(target_residual, iterations_left);
  }

  // RMS over the cells of R*_ν̃/V before the last update.
  double turbulence_residual() const { return turbulence_residual_; }
  PseudoTimeSolver& flow_solver() { return *flow_; }

 private:
  // One implicit step of ν̃; FAILED_PRECONDITION naming the cell where it
  // is not finite.
  absl::Status RelaxTurbulence(std::vector<double>& u, double cfl,
                               const PhysicalTimeTerms* physical);

  std::unique_ptr<PseudoTimeSolver> flow_;
  flow::ResidualEvaluator& residual_;
  std::vector<double> r_, diagonal_, delta_;
  double turbulence_residual_ = 0.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_SEGREGATED_TURBULENCE_H_
