#include "solver/time/dual_time_stepper.h"

#include "absl/strings/str_cat.h"

namespace dynderiv::time {

DualTimeStepper::DualTimeStepper(PseudoTimeSolver& solver,
                                 const PseudoTimeControls& inner)
    : solver_(solver), inner_(inner) {}

absl::StatusOr<StepReport> DualTimeStepper::Step(std::vector<double>& u,
                                                 double dt,
                                                 const CoupledUpdate& coupled) {
  const bool bdf2 = steps_ > 0 && dt == last_dt_;
  u_nm1_.swap(u_n_);
  u_n_ = u;
  PhysicalTimeTerms terms;
  terms.dt = dt;
  terms.u_n = &u_n_;
  if (bdf2) {
    terms.a0 = 1.5;
    terms.a1 = -2.0;
    terms.a2 = 0.5;
    terms.u_nm1 = &u_nm1_;
  } else {
    terms.a0 = 1.0;
    terms.a1 = -1.0;
    terms.a2 = 0.0;
  }
  PseudoTimeControls controls = inner_;
  if (steps_ > 0) controls.cfl_ramp_iterations = 0;
  solver_.BeginStep();
  auto inner =
      IterateToConvergence(solver_, u, controls, &terms, nullptr, coupled);
  ++steps_;
  last_dt_ = dt;
  if (!inner.ok()) {
    return absl::Status(
        inner.status().code(),
        absl::StrCat("physical step ", steps_, ", ", inner.status().message()));
  }
  StepReport report;
  report.step = steps_;
  report.inner_iterations = inner->iterations;
  report.initial_residual = inner->initial_residual;
  report.final_residual = inner->final_residual;
  report.orders_dropped = inner->orders_dropped;
  report.converged = inner->converged;
  report.bdf2 = bdf2;
  return report;
}

}  // namespace dynderiv::time
