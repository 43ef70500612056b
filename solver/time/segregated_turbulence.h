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
// thin-layer diffusion, the destruction's diagonal), solved by symmetric
// Gauss–Seidel over the grid lines of k (RelaxTurbulenceLines), each line
// exactly (the Thomas algorithm), so the result does not depend on the
// number of threads.
//
// The residual reported (and judged) is the larger of the flow's density
// residual and the ν̃ residual over ν̃∞ (both per unit volume): a flow
// converged about an eddy viscosity still growing is not converged (the
// Mach 2.5 plate dropped 6 orders in 48 Newton iterations to its laminar
// friction, a quarter of the turbulent one, while ν̃ was still at the
// start). ν̃ takes the flow solver's own CFL where it grows one
// (Newton–Krylov's), else the one given: at the base CFL the steady flow
// converged about a laminar layer first and ν̃ grew over thousands of
// iterations, and in dual time ν̃ fell 0.1 orders an iteration while the
// flow fell 7 orders in 20, so that the steps of the ANSR 5-caliber RANS
// pitch (20 × 8 × 48) took 36.6 iterations on average and 4 of 27 stopped
// at the cap.
// Approximately solves [diagonal + couplings]·Δ = −r for the turbulence
// model's last Evaluate (its LowToHigh/HighToLow couplings; `diagonal` and
// `r` per interior cell, interior order) by `sweeps` passes of line
// Gauss–Seidel, each line of k exact (the Thomas algorithm): red–black over
// the lines, or with `plane_order` symmetric over the planes of i (the
// lines of a plane red–black in j), as numerics.line_order orders the
// flow's lines. Δ starts from `delta` as given. The result does not depend
// on the thread count.
void RelaxTurbulenceLines(const flow::FlowBlock& block,
                          const flow::SpalartAllmaras& model,
                          const std::vector<double>& diagonal,
                          const std::vector<double>& r, int sweeps,
                          bool plane_order, std::vector<double>& delta);

class SegregatedTurbulenceSolver : public PseudoTimeSolver {
 public:
  // Symmetric sweeps of the line Gauss–Seidel per iteration.
  static constexpr int kSweeps = 2;
  // The fraction of ν̃'s step taken. At Newton's CFL (1e5–1e7) the flow
  // and ν̃, each solved almost exactly for the other frozen, fall into a
  // two-cycle. In a steady solve it sat in the corner of the turbulent
  // plate's wall and pressure outlet, the residual stalling 5 orders down
  // (the Resource reports that corner as anomalous for CFL3D and FUN3D
  // too); 0.7 took the Mach 0.2 plate (TMR domain, 96 × 80) 8 orders in
  // 105 iterations instead of 177, its 64 × 48 grid in 120 instead of a
  // stall, and the Mach 2.5 plate in 112 instead of 145. In dual time the
  // ANSR pitch's steps (above, at the flow's CFL) took 20.5 iterations on
  // average with the whole step, 15.2 with 0.95, 11.5–12.9 with 0.7–0.9
  // and 17.3 with 0.5, every step converged (docs/viscous_flow.md).
  static constexpr double kRelaxation = 0.7;

  // REQUIRES: `residual` outlives this and has a turbulence model.
  // `plane_order`: numerics.line_order "planes" (RelaxTurbulenceLines).
  SegregatedTurbulenceSolver(std::unique_ptr<PseudoTimeSolver> flow,
                             flow::ResidualEvaluator& residual,
                             bool plane_order);

  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override;
  const std::vector<double>& residual() const override {
    return flow_->residual();
  }
  void BeginStep() override { flow_->BeginStep(); }
  void SetGoal(double target_residual, int iterations_left) override {
    flow_->SetGoal(target_residual, iterations_left);
  }

  double last_cfl() const override { return flow_->last_cfl(); }

  // RMS over the cells of R*_ν̃/V before the last update (or of the last
  // ResidualNorm).
  double turbulence_residual() const { return turbulence_residual_; }

 private:
  // R*_ν̃ into r_ (the flow's ghosts and primitives refreshed from u) and
  // its RMS per unit volume into turbulence_residual_; with `cfl` > 0 also
  // the diagonal of the implicit step at that CFL.
  void EvaluateTurbulence(std::vector<double>& u, double cfl,
                          const PhysicalTimeTerms* physical);
  // One implicit step of ν̃; FAILED_PRECONDITION naming the cell where it
  // is not finite.
  absl::Status RelaxTurbulence(std::vector<double>& u, double cfl,
                               const PhysicalTimeTerms* physical);
  // The residual judged: max(flow, ν̃ residual / ν̃∞).
  double Combined(double flow_residual) const;

  std::unique_ptr<PseudoTimeSolver> flow_;
  flow::ResidualEvaluator& residual_;
  std::vector<double> r_, diagonal_, delta_;
  double turbulence_residual_ = 0.0;
  bool plane_order_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_SEGREGATED_TURBULENCE_H_
