#include "solver/run/unsteady_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/flow/residual.h"
#include "solver/ident/forced_identification.h"
#include "solver/ident/free_identification.h"
#include "solver/motion/free_pitch_oscillator.h"
#include "solver/run/checkpoint.h"
#include "solver/run/history_channels.h"
#include "solver/status/status_macros.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/lu_sgs.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Relative change between two cycles' derivative lists; infinite when
// they are not comparable. A value near zero is judged against the
// largest of the list, so a vanishing derivative does not block
// convergence.
double RelativeChange(const std::vector<double>& a,
                      const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return INFINITY;
  double scale = 0.0;
  for (double v : b) scale = std::max(scale, std::abs(v));
  double change = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double denominator = std::max({std::abs(b[i]), 0.01 * scale, 1e-12});
    change = std::max(change, std::abs(a[i] - b[i]) / denominator);
  }
  return change;
}

class UnsteadyRun {
 public:
  UnsteadyRun(const spec::FlowSetup& setup, const spec::RunPlan& plan,
              const RunControls& controls)
      : setup_(setup),
        plan_(plan),
        controls_(controls),
        block_(setup.grid.grid.blocks[0], setup.grid.grid.patches,
               setup.moment_centre),
        residual_(block_, setup.gas, setup.scheme,
                  flow::FreestreamState(setup.mach, setup.gas.gamma, 0.0,
                                        setup.beta)),
        lusgs_(residual_),
        stepper_(lusgs_, InnerControls(setup)),
        free_(plan.kind == spec::MotionKind::kFree) {
    if (free_) {
      oscillator_.emplace(plan.inertia, plan.damping, plan.initial_theta,
                          plan.initial_rate);
    }
  }

  absl::StatusOr<CaseResult> Run();

 private:
  static time::PseudoTimeControls InnerControls(const spec::FlowSetup& s) {
    time::PseudoTimeControls c = s.steady;
    c.max_iterations = s.max_inner_iterations;
    c.residual_drop = s.inner_residual_drop;
    return c;
  }

  motion::MotionState PrescribedState(double t) const {
    return plan_.motion->At(t);
  }
  void MoveTo(const motion::MotionState& s) {
    block_.SetPose(motion::PoseOf(s, setup_.moment_centre));
  }
  absl::Status Start();
  absl::Status Resume();
  absl::StatusOr<time::StepReport> Advance(int step);
  absl::Status Record(int step, const motion::MotionState& s,
                      const time::StepReport& report);
  void IdentifyCycle(int cycle, CaseResult& result);
  void Finish(CaseResult& result);
  absl::Status Checkpoint(int step);

  const spec::FlowSetup& setup_;
  const spec::RunPlan& plan_;
  const RunControls& controls_;
  flow::FlowBlock block_;
  flow::ResidualEvaluator residual_;
  time::LuSgsSolver lusgs_;
  time::DualTimeStepper stepper_;
  const bool free_;
  std::optional<motion::FreePitchOscillator> oscillator_;
  std::vector<double> u_;
  std::vector<double> scratch_;
  std::vector<double> time_;
  std::map<std::string, std::vector<double>> columns_;
  // The convergence memory of the per-cycle identification.
  int cycles_identified_ = 0;
  std::vector<double> last_values_;
  bool converged_ = false;
  int start_step_ = 0;
  int last_checkpoint_ = -1;
  std::string last_identification_error_;
};

absl::Status UnsteadyRun::Start() {
  const motion::MotionState s0 =
      free_ ? oscillator_->Current() : PrescribedState(0.0);
  MoveTo(s0);
  u_.assign(size_t(flow::kVars * block_.StoredCells()), 0.0);
  const flow::Conservative q =
      setup_.gas.ToConservative(residual_.freestream());
  for (int64_t c = 0; c < block_.StoredCells(); ++c) {
    for (int m = 0; m < flow::kVars; ++m) u_[flow::kVars * c + m] = q[m];
  }
  // The initial state is the steady flow about the body held at its t = 0
  // pose (with the grid velocities of that instant).
  auto steady = time::IterateToConvergence(
      lusgs_, u_, setup_.steady, nullptr, [&](int it, double res) {
        if (!controls_.observers.empty()) {
          const loads::Coefficients c =
              loads::IntegrateLoads(residual_, setup_.reference, s0.alpha, 0.0);
          for (RunObserver* o : controls_.observers) o->OnIteration(it, res, c);
        }
        return controls_.cancel == nullptr || !controls_.cancel->cancelled();
      });
  if (!steady.ok()) {
    return absl::Status(
        steady.status().code(),
        absl::StrCat("initial steady solution: ", steady.status().message()));
  }
  time::StepReport report;
  report.inner_iterations = steady->iterations;
  report.final_residual = steady->final_residual;
  report.orders_dropped = steady->orders_dropped;
  RETURN_IF_ERROR(Record(0, s0, report));
  if (free_) oscillator_->SetInitialMoment(columns_[channel::kCm].back());
  return absl::OkStatus();
}

absl::Status UnsteadyRun::Resume() {
  auto cp = ReadCheckpoint(controls_.checkpoint_path);
  if (!cp.ok()) return cp.status();
  if (cp->spec_fingerprint != controls_.spec_fingerprint ||
      cp->cells != block_.CellCount() || cp->has_oscillator != free_ ||
      cp->u.size() != size_t(flow::kVars * block_.StoredCells())) {
    return absl::FailedPreconditionError(absl::StrCat(
        controls_.checkpoint_path,
        ": the checkpoint belongs to another case (spec or grid differs); "
        "run without --resume to start over"));
  }
  u_ = std::move(cp->u);
  stepper_.Restore(std::move(cp->u_n), std::move(cp->u_nm1), cp->last_dt,
                   cp->stepper_steps);
  if (free_) oscillator_->Restore(cp->oscillator);
  cycles_identified_ = cp->cycles_identified;
  last_values_ = std::move(cp->last_values);
  converged_ = cp->converged;
  time_ = std::move(cp->time);
  for (size_t c = 0; c < cp->channel_names.size(); ++c) {
    columns_[cp->channel_names[c]] = std::move(cp->channels[c]);
  }
  start_step_ = cp->step;
  return absl::OkStatus();
}

absl::Status UnsteadyRun::Checkpoint(int step) {
  if (controls_.checkpoint_path.empty()) return absl::OkStatus();
  CheckpointState cp;
  cp.spec_fingerprint = controls_.spec_fingerprint;
  cp.cells = block_.CellCount();
  cp.step = step;
  cp.u = u_;
  cp.u_n = stepper_.previous();
  cp.u_nm1 = stepper_.before_previous();
  cp.last_dt = stepper_.last_dt();
  cp.stepper_steps = stepper_.steps_taken();
  cp.has_oscillator = free_;
  if (free_) cp.oscillator = oscillator_->levels();
  cp.cycles_identified = cycles_identified_;
  cp.last_values = last_values_;
  cp.converged = converged_;
  cp.time = time_;
  for (const auto& [name, values] : columns_) {
    cp.channel_names.push_back(name);
    cp.channels.push_back(values);
  }
  RETURN_IF_ERROR(WriteCheckpoint(controls_.checkpoint_path, cp));
  last_checkpoint_ = step;
  for (RunObserver* o : controls_.observers) o->OnCheckpoint(step);
  return absl::OkStatus();
}

absl::StatusOr<time::StepReport> UnsteadyRun::Advance(int step) {
  const double dt = plan_.time_step;
  if (!free_) {
    MoveTo(PrescribedState(step * dt));
    return stepper_.Step(u_, dt);
  }
  // Strong coupling: after every inner iteration the moment of the latest
  // flow moves the structure, and the grid follows, until the flow has
  // converged and the structure has stopped changing. The moment handed
  // to the structure is relaxed by Aitken's Δ² factor (Irons & Tuck 1969;
  // Küttler & Wall 2008), reset every step: a light structure fed the
  // moments of a flow still far from convergence would otherwise swing
  // the grid until the flow breaks down.
  motion::MotionState s = oscillator_->BeginStep(dt);
  MoveTo(s);
  const double increment_scale =
      std::max(std::abs(s.theta - oscillator_->Current().theta), 1e-12);
  double used = oscillator_->levels().moment_n;  // the predictor's moment
  double previous_residual = 0.0, omega = 0.5;
  bool first = true;
  auto report = stepper_.Step(u_, dt, [&]() {
    const double measured =
        loads::IntegrateLoads(residual_, setup_.reference, s.alpha, 0.0).Cm;
    const double r = measured - used;
    if (!first && r != previous_residual) {
      omega = std::clamp(-omega * previous_residual / (r - previous_residual),
                         0.05, 1.0);
    }
    first = false;
    previous_residual = r;
    used += omega * r;
    const double cm = used;
    const motion::MotionState next = oscillator_->Trial(cm);
    const bool settled =
        std::abs(next.theta - s.theta) <= 1e-4 * increment_scale;
    s = next;
    MoveTo(s);
    return settled;
  });
  if (!report.ok()) {
    return absl::Status(
        report.status().code(),
        absl::StrCat(report.status().message(),
                     " (free motion: with a small motion.free.inertia a "
                     "large numerics.time_step can make the coupling "
                     "unstable; try a smaller time step)"));
  }
  return report;
}

absl::Status UnsteadyRun::Record(int step, const motion::MotionState& s,
                                 const time::StepReport& report) {
  // The loads of the converged state (the inner iterations' last residual
  // was that of the state before their last update).
  scratch_.resize(u_.size());
  residual_.Evaluate(u_, scratch_);
  const loads::Coefficients c =
      loads::IntegrateLoads(residual_, setup_.reference, s.alpha, 0.0);
  for (double v : {c.CN, c.CA, c.Cm}) {
    if (!std::isfinite(v)) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "physical step %d (t* = %g): non-finite loads; reduce "
          "numerics.cfl or the time step",
          step, s.t));
    }
  }
  StepSample sample;
  sample.step = step;
  sample.t = s.t;
  sample.channels = {
      {channel::kAlphaDeg, s.alpha * kRadToDeg},
      {channel::kThetaDeg, s.theta * kRadToDeg},
      {channel::kQ, s.q},
      {channel::kZ, s.z},
      {channel::kCN, c.CN},
      {channel::kCA, c.CA},
      {channel::kCY, c.CY},
      {channel::kCl, c.Cl},
      {channel::kCm, c.Cm},
      {channel::kCn, c.Cn},
      {channel::kCL, c.CL},
      {channel::kCD, c.CD},
      {channel::kInnerIterations, double(report.inner_iterations)},
      {channel::kResidual, report.final_residual},
      {channel::kResidualDrop, report.orders_dropped}};
  time_.push_back(s.t);
  for (const auto& [name, value] : sample.channels) {
    columns_[name].push_back(value);
  }
  for (RunObserver* o : controls_.observers) o->OnStep(sample);
  std::optional<FlowFields> fields;
  for (RunObserver* o : controls_.observers) {
    const int every = o->SnapshotInterval();
    if (every <= 0 || step % every != 0) continue;
    if (!fields) fields = CellFields(block_, residual_);
    o->OnSnapshot(step, s.t, *fields, block_.pose());
  }
  return absl::OkStatus();
}

void UnsteadyRun::IdentifyCycle(int cycle, CaseResult& result) {
  if (cycle < plan_.min_cycles) return;
  ident::TimeHistory history(time_, columns_);
  auto r = ident::IdentifyForced(history, spec::ForcedOptionsOf(plan_));
  if (!r.ok()) {
    // Usually a transient not yet decayed; it matters only if no later
    // cycle succeeds (Finish reports it then).
    last_identification_error_ =
        absl::StrCat("cycle ", cycle, ": ", r.status().message());
    return;
  }
  std::vector<double> values;
  for (const auto& d : r->derivatives) values.push_back(d.value);
  const bool comparable = cycles_identified_ > 0;
  converged_ = comparable && RelativeChange(values, last_values_) <
                                 plan_.convergence_tolerance;
  last_values_ = values;
  ++cycles_identified_;
  result.identification = *r;
  for (RunObserver* o : controls_.observers) o->OnCycle(cycle, *r);
}

void UnsteadyRun::Finish(CaseResult& result) {
  result.history = ident::TimeHistory(time_, columns_);
  if (free_) {
    ident::FreeOptions options;
    options.inertia = plan_.inertia;
    options.damping = plan_.damping;
    options.methods = plan_.methods;
    options.normalization = plan_.normalization;
    auto r = ident::IdentifyFree(result.history, options);
    if (r.ok()) {
      result.identification = *r;
      result.converged = true;
      if (r->frequency > 0.0) {
        const double per_cycle =
            2.0 * std::numbers::pi / r->frequency / plan_.time_step;
        if (per_cycle < 16.0) {
          result.warnings.push_back(absl::StrFormat(
              "numerics.time_step = %g resolves only %.1f steps per "
              "oscillation cycle (fewer than 16): the damping is not reliable",
              plan_.time_step, per_cycle));
        }
      }
    } else {
      result.warnings.push_back(
          absl::StrCat("identification failed: ", r.status().message()));
    }
  } else {
    if (result.identification.derivatives.empty()) {
      // A resumed run that had already converged (or a cancel before the
      // next cycle): identify what the history holds.
      auto r =
          ident::IdentifyForced(result.history, spec::ForcedOptionsOf(plan_));
      if (r.ok()) {
        result.identification = *r;
      } else if (last_identification_error_.empty()) {
        last_identification_error_ = std::string(r.status().message());
      }
    }
    if (result.identification.derivatives.empty() &&
        !last_identification_error_.empty()) {
      result.warnings.push_back(
          absl::StrCat("identification failed: ", last_identification_error_));
    }
    result.converged = converged_;
    if (!converged_ && !result.cancelled) {
      result.warnings.push_back(absl::StrFormat(
          "not converged: the derivatives still changed by more than "
          "identification.convergence_tolerance = %g after %d cycles",
          plan_.convergence_tolerance, result.cycles));
    }
  }
  for (const std::string& w : result.identification.warnings) {
    result.warnings.push_back(w);
  }
  // Steps whose inner iterations stopped on the cap: the time accuracy
  // is then that of a partly converged implicit step.
  const std::vector<double>& drops = columns_[channel::kResidualDrop];
  int capped = 0;
  double worst = INFINITY;
  for (size_t n = 1; n < drops.size(); ++n) {
    if (drops[n] < setup_.inner_residual_drop) {
      ++capped;
      worst = std::min(worst, drops[n]);
    }
  }
  if (capped > 0) {
    result.warnings.push_back(absl::StrFormat(
        "%d of %d physical steps stopped at numerics.max_inner_iterations = "
        "%d before the inner residual dropped numerics.inner_residual_drop "
        "= %g orders (worst %.2f orders)",
        capped, int(drops.size()) - 1, setup_.max_inner_iterations,
        setup_.inner_residual_drop, worst));
  }
  // Mean coefficients over the analysed window (free: the whole record).
  const double lo = free_ ? -INFINITY : result.identification.window_start;
  const double hi = free_ ? INFINITY : result.identification.window_end;
  const double eps = 1e-9 * plan_.time_step;
  double* targets[] = {&result.coefficients.CN, &result.coefficients.CA,
                       &result.coefficients.CY, &result.coefficients.Cl,
                       &result.coefficients.Cm, &result.coefficients.Cn,
                       &result.coefficients.CL, &result.coefficients.CD};
  const char* names[] = {channel::kCN, channel::kCA, channel::kCY,
                         channel::kCl, channel::kCm, channel::kCn,
                         channel::kCL, channel::kCD};
  for (int c = 0; c < 8; ++c) {
    const std::vector<double>& v = columns_[names[c]];
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < time_.size(); ++i) {
      // (lo, hi]: a whole number of periods without the repeated endpoint.
      if (time_[i] > lo + eps && time_[i] <= hi + eps) {
        sum += v[i];
        ++n;
      }
    }
    *targets[c] = n > 0 ? sum / n : 0.0;
  }
}

absl::StatusOr<CaseResult> UnsteadyRun::Run() {
  CaseResult result;
  result.kind = plan_.kind;
  result.warnings = plan_.warnings;
  if (controls_.resume) {
    RETURN_IF_ERROR(Resume());
    result.warnings.push_back(
        absl::StrCat("resumed from the checkpoint at step ", start_step_));
  } else {
    RETURN_IF_ERROR(Start());
    // Stopped inside the steady start: its state is not the converged
    // initial flow, so it is not checkpointed; the next run starts over
    // and computes exactly what an uninterrupted one would.
    if (controls_.cancel != nullptr && controls_.cancel->cancelled()) {
      result.cancelled = true;
      result.steps = 0;
      result.history = ident::TimeHistory(time_, columns_);
      return result;
    }
  }
  const auto started = std::chrono::steady_clock::now();
  const int spc = free_ ? 0 : plan_.steps_per_cycle;
  int step = start_step_;
  result.cycles = spc > 0 ? step / spc : 0;
  while (step < plan_.max_steps && !converged_) {
    if (controls_.cancel != nullptr && controls_.cancel->cancelled()) {
      result.cancelled = true;
      RETURN_IF_ERROR(Checkpoint(step));
      break;
    }
    auto report = Advance(step + 1);
    if (!report.ok()) return report.status();
    ++step;
    if (free_) oscillator_->Accept();
    const motion::MotionState recorded =
        free_ ? oscillator_->Current()
              : PrescribedState(step * plan_.time_step);
    RETURN_IF_ERROR(Record(step, recorded, *report));
    if (spc > 0 && step % spc == 0) {
      result.cycles = step / spc;
      IdentifyCycle(result.cycles, result);
    }
    if (step % plan_.checkpoint_interval == 0) {
      RETURN_IF_ERROR(Checkpoint(step));
    }
    const double elapsed = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - started)
                               .count();
    RunProgress progress;
    progress.step = step;
    progress.max_steps = plan_.max_steps;
    progress.cycle = result.cycles;
    progress.percent = 100.0 * step / plan_.max_steps;
    progress.elapsed_s = elapsed;
    progress.eta_s = elapsed / (step - start_step_) * (plan_.max_steps - step);
    progress.residual = report->final_residual;
    for (RunObserver* o : controls_.observers) o->OnProgress(progress);
  }
  result.steps = step;
  result.checkpoint_step = last_checkpoint_;
  Finish(result);
  return result;
}

}  // namespace

absl::StatusOr<CaseResult> RunUnsteady(const spec::FlowSetup& setup,
                                       const spec::RunPlan& plan,
                                       const RunControls& controls) {
#ifdef _OPENMP
  if (setup.threads > 0) omp_set_num_threads(setup.threads);
#endif
  UnsteadyRun run(setup, plan, controls);
  return run.Run();
}

}  // namespace dynderiv::run
