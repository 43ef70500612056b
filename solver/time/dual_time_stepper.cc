#include "solver/time/dual_time_stepper.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "solver/flow/flow_block.h"

namespace dynderiv::time {
namespace {

// u = Uⁿ + r·(Uⁿ − Uⁿ⁻¹), r = Δt/Δtⁿ⁻¹, the linear extrapolation in time,
// cell by cell where it keeps density and internal energy positive (Uⁿ
// elsewhere): with the start O(Δt²) from the solution instead of O(Δt), the
// inner iterations have less to remove. The doubles of the part past its
// flow (a turbulence model's ν̃, which SA-neg lets go negative) are
// extrapolated everywhere.
void ExtrapolateStart(const std::vector<double>& u_n,
                      const std::vector<double>& u_nm1, double r,
                      const DualTimeStepper::StatePart& part,
                      std::vector<double>& u) {
  constexpr int n = flow::kVars;
  const size_t flow_end = part.begin + part.flow;
  for (size_t c = flow_end; c < part.end; ++c) {
    u[c] = u_n[c] + r * (u_n[c] - u_nm1[c]);
  }
  for (size_t c = part.begin; c + n <= flow_end; c += n) {
    double q[n];
    for (int m = 0; m < n; ++m) {
      q[m] = u_n[c + m] + r * (u_n[c + m] - u_nm1[c + m]);
    }
    const double kinetic = 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(q[0] > 0.0) || !(q[4] * q[0] > kinetic)) continue;
    for (int m = 0; m < n; ++m) u[c + m] = q[m];
  }
}

}  // namespace

DualTimeStepper::DualTimeStepper(PseudoTimeSolver& solver,
                                 const PseudoTimeControls& inner,
                                 bool extrapolate_start)
    : solver_(solver), inner_(inner), extrapolate_start_(extrapolate_start) {}

absl::StatusOr<StepReport> DualTimeStepper::Step(std::vector<double>& u,
                                                 double dt,
                                                 const CoupledUpdate& coupled) {
  const bool bdf2 = steps_ > 0 && dt == last_dt_;
  u_nm1_.swap(u_n_);
  u_n_ = u;
  const bool extrapolate = extrapolate_start_ && steps_ > 0 && last_dt_ > 0.0 &&
                           u_nm1_.size() == u.size();
  if (extrapolate) {
    if (parts_.empty()) {
      ExtrapolateStart(u_n_, u_nm1_, dt / last_dt_, {0, u.size(), u.size()}, u);
    }
    for (const StatePart& part : parts_) {
      ExtrapolateStart(u_n_, u_nm1_, dt / last_dt_, part, u);
    }
  }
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
  // "previous" keeps round 1's rule whole: the drop from the step's own
  // first residual, so a stored case resumed repeats what it ran.
  controls.reference_residual = extrapolate_start_ ? reference_floor_ : 0.0;
  double own_reference = 0.0;  // R*(Uⁿ); the first residual without
  if (extrapolate) {
    // The drop is measured from the residual of Uⁿ, the start without
    // the extrapolation: a better start must not make the target harder,
    // and inner_residual_drop keeps one meaning for either start.
    auto from = solver_.ResidualNorm(u_n_, &terms);
    if (!from.ok()) {
      return absl::Status(from.status().code(),
                          absl::StrCat("physical step ", steps_ + 1, ", ",
                                       from.status().message()));
    }
    own_reference = *from;
    controls.reference_residual = std::max(controls.reference_residual, *from);
  }
  solver_.BeginStep();
  auto inner =
      IterateToConvergence(solver_, u, controls, &terms, observer_, coupled);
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
  report.initial_residual = extrapolate ? own_reference : inner->first_residual;
  report.start_residual = inner->first_residual;
  report.final_residual = inner->final_residual;
  report.orders_dropped = inner->orders_dropped;
  report.converged = inner->converged;
  report.bdf2 = bdf2;
  return report;
}

}  // namespace dynderiv::time
