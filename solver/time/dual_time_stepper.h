#ifndef DYNDERIV_SOLVER_TIME_DUAL_TIME_STEPPER_H_
#define DYNDERIV_SOLVER_TIME_DUAL_TIME_STEPPER_H_

#include <vector>

#include "absl/status/statusor.h"
#include "solver/time/pseudo_time.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// What one physical step did: the inner iterations and their residual drop,
// reported per step so a run can show (and a user can judge) how well each
// step converged.
struct StepReport {
  int step = 0;
  int inner_iterations = 0;
  // R*(Uⁿ): the step's own reference (the drop is measured from it or
  // the floor, whichever is larger).
  double initial_residual = 0.0;
  double start_residual = 0.0;  // the first iteration's, R*(start)
  double final_residual = 0.0;
  double orders_dropped = 0.0;
  bool converged = false;
  bool bdf2 = false;
  // The Cauchy measure of the loads at the last iteration (set by the
  // caller that runs the test; 0 without one).
  double load_change = 0.0;
};

// Implicit dual time stepping (Jameson, AIAA 91-1596, 1991): BDF2 in
// physical time (BDF1 on the first step and after a change of Δt), the
// nonlinear system of each step solved in pseudo time (LU-SGS or line-implicit)
// until the inner residual has dropped `inner.residual_drop` orders or
// `inner.max_iterations` iterations. Each step after the first may start
// from the extrapolation 2Uⁿ − Uⁿ⁻¹ (for a constant Δt). The CFL ramp applies
// to the first step only.
//
// The caller moves the grid (FlowBlock::SetPose) to the new time level
// before each Step; on rigidly moving grids the volumes are constant, so
// the scheme keeps the geometric conservation law.
class DualTimeStepper {
 public:
  // `extrapolate_start` false starts each step from Uⁿ (numerics.step_start
  // "previous").
  DualTimeStepper(PseudoTimeSolver& solver, const PseudoTimeControls& inner,
                  bool extrapolate_start);

  // Advances `u` by dt. A positivity failure names the step too.
  // `coupled` (optional) runs after every inner iteration (strong coupling
  // with the structure, see CoupledUpdate).
  absl::StatusOr<StepReport> Step(std::vector<double>& u, double dt,
                                  const CoupledUpdate& coupled = nullptr);

  // The two time levels BDF2 needs (for checkpoints).
  const std::vector<double>& previous() const { return u_n_; }
  const std::vector<double>& before_previous() const { return u_nm1_; }
  int steps_taken() const { return steps_; }
  // The next step's drop is measured from at least this residual (0: from
  // its own start). A step's own reference is small where the flow
  // changes little (at the turning points of an oscillation); the caller
  // passes the largest reference of the last cycle, so that the target is
  // one accuracy for the whole cycle. Not checkpointed: the caller derives
  // it from what is (the run's history). Ignored without the extrapolated
  // start, which keeps round 1's rule.
  void set_reference_floor(double floor) { reference_floor_ = floor; }
  // Runs after every inner iteration of every step (IterateToConvergence's
  // observer: returning false ends the step's iterations there).
  void set_iteration_observer(IterationObserver observer) {
    observer_ = std::move(observer);
  }
  // Where the state's flow doubles are, block by block: each part's first
  // `flow` doubles from `begin` (5 per stored cell); the rest of the part,
  // up to `end`, a turbulence model's, extrapolates without the flow's
  // positivity rule. None given: all of the state is flow.
  struct StatePart {
    size_t begin = 0, flow = 0, end = 0;
  };
  void set_state_parts(std::vector<StatePart> parts) {
    parts_ = std::move(parts);
  }
  double last_dt() const { return last_dt_; }
  // Continues from a checkpoint of the accessors above.
  void Restore(std::vector<double> previous, std::vector<double> before,
               double last_dt, int steps) {
    u_n_ = std::move(previous);
    u_nm1_ = std::move(before);
    last_dt_ = last_dt;
    steps_ = steps;
  }

 private:
  PseudoTimeSolver& solver_;
  PseudoTimeControls inner_;
  bool extrapolate_start_;
  double reference_floor_ = 0.0;
  IterationObserver observer_;
  std::vector<double> u_n_, u_nm1_;
  double last_dt_ = 0.0;
  int steps_ = 0;
  std::vector<StatePart> parts_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_DUAL_TIME_STEPPER_H_
