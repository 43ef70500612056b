#include "solver/run/unsteady_run.h"

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/flow/residual.h"
#include "solver/ident/forced_identification.h"
#include "solver/ident/free_identification.h"
#include "solver/loads/wall_y_plus.h"
#include "solver/motion/free_coupling.h"
#include "solver/motion/free_pitch_oscillator.h"
#include "solver/run/base_part.h"
#include "solver/run/checkpoint_plugin.h"
#include "solver/run/cycle_convergence.h"
#include "solver/run/flow_model.h"
#include "solver/run/history_channels.h"
#include "solver/run/non_finite_load_guard.h"
#include "solver/run/run_history.h"
#include "solver/run/step_plugin.h"
#include "solver/run/thread_governor.h"
#include "solver/status/status_macros.h"
#include "solver/time/cauchy_test.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/solver_registry.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Inner iterations the loads' Cauchy test looks back over.
constexpr int kLoadTestWindow = 5;

// The time loop: moves the grid, steps the flow, records each step and
// identifies each cycle. Checkpoints and the non-finite guard are plugins;
// the free coupling, the convergence test and the history are their own
// classes.
class UnsteadyRun {
 public:
  UnsteadyRun(const spec::FlowSetup& setup, const spec::RunPlan& plan,
              const RunControls& controls)
      : setup_(setup),
        plan_(plan),
        controls_(controls),
        flow_(setup.grid.grid, setup.moment_centre, setup.gas, setup.scheme,
              flow::FreestreamState(setup.mach, setup.gas.gamma, 0.0,
                                    setup.beta)),
        solver_(MakeSolver(setup, flow_)),
        stepper_(*solver_, InnerControls(setup), setup.extrapolate_start),
        free_(plan.kind == spec::MotionKind::kFree),
        load_test_(kLoadTestWindow, setup.inner_load_tolerance),
        convergence_(plan.convergence_tolerance),
        governor_(setup.threads) {
    if (free_) {
      oscillator_.emplace(plan.inertia, plan.damping, plan.initial_theta,
                          plan.initial_rate);
      coupling_.emplace(*oscillator_);
    }
    // In each block's part a turbulence model's ν̃ follows the flow's five
    // per stored cell.
    std::vector<time::DualTimeStepper::StatePart> parts;
    for (int b = 0; b < flow_.size(); ++b) {
      const size_t begin = flow_.Offset(b);
      parts.push_back({begin,
                       size_t(flow::kVars * flow_.block(b).StoredCells()),
                       begin + flow_.residual(b).StateSize()});
    }
    stepper_.set_state_parts(std::move(parts));
    // Within a step too: one step of a large grid is seconds.
    stepper_.set_iteration_observer([this](int, double) {
      governor_.Update();
      return true;
    });
    plugins_.push_back(&guard_);
    if (!controls.checkpoint_path.empty()) {
      checkpoint_.emplace(controls.checkpoint_path, controls.spec_fingerprint,
                          plan.checkpoint_interval, controls.observers);
      plugins_.push_back(&*checkpoint_);
    }
  }

  absl::StatusOr<CaseResult> Run();

 private:
  // The flow model first: the registry wraps a RANS flow's solver.
  static std::unique_ptr<time::PseudoTimeSolver> MakeSolver(
      const spec::FlowSetup& setup, flow::MultiBlockFlow& flow) {
    ApplyFlowModel(setup, flow);
    return time::MakePseudoTimeSolver(setup.inner_solver, flow);
  }
  static time::PseudoTimeControls InnerControls(const spec::FlowSetup& s) {
    time::PseudoTimeControls c = s.steady;
    c.max_iterations = s.max_inner_iterations;
    c.residual_drop = s.inner_residual_drop;
    // The ramp guards the steady start from a uniform flow. The physical
    // steps start from that converged flow: ramped again, the first step
    // spent its iterations at CFL 1–16 and stopped at the cap 1.6–1.9
    // orders down (the blunt cone, the quarter-chord flap).
    c.cfl_ramp_iterations = 0;
    return c;
  }

  motion::MotionState PrescribedState(double t) const {
    return plan_.motion->At(t);
  }
  void MoveTo(const motion::MotionState& s) {
    flow_.SetPose(motion::PoseOf(s, setup_.moment_centre));
  }
  UnsteadyState State(int step) const {
    UnsteadyState state;
    state.step = step;
    state.cells = flow_.CellCount();
    state.u = &u_;
    state.stepper = &stepper_;
    state.oscillator = free_ ? &*oscillator_ : nullptr;
    state.convergence = &convergence_;
    state.history = &history_;
    return state;
  }
  absl::Status Start();
  absl::Status Resume();
  absl::StatusOr<time::StepReport> Advance(int step);
  bool LoadsSettled(const loads::Coefficients& c);
  absl::Status Record(int step, const motion::MotionState& s,
                      const time::StepReport& report);
  void IdentifyCycle(int cycle, CaseResult& result);
  void FinishFree(CaseResult& result) const;
  void FinishForced(CaseResult& result);
  void Finish(CaseResult& result);
  void FinishBase(double lo, double hi, CaseResult& result) const;

  const spec::FlowSetup& setup_;
  const spec::RunPlan& plan_;
  const RunControls& controls_;
  flow::MultiBlockFlow flow_;
  std::unique_ptr<time::PseudoTimeSolver> solver_;
  time::DualTimeStepper stepper_;
  const bool free_;
  std::optional<motion::FreePitchOscillator> oscillator_;
  std::optional<motion::FreeCoupling> coupling_;
  time::CauchyTest load_test_;
  CycleConvergence convergence_;
  RunHistory history_;
  NonFiniteLoadGuard guard_;
  std::optional<CheckpointPlugin> checkpoint_;
  std::vector<StepPlugin*> plugins_;
  ThreadGovernor governor_;
  std::vector<double> u_;
  std::vector<double> scratch_;
  int start_step_ = 0;
  std::string last_identification_error_;
};

absl::Status UnsteadyRun::Start() {
  const motion::MotionState s0 =
      free_ ? oscillator_->Current() : PrescribedState(0.0);
  MoveTo(s0);
  u_ = flow_.UniformState(
      setup_.gas.ToConservative(flow_.residual(0).freestream()));
  // The initial state is the steady flow about the body held at its t = 0
  // pose (with the grid velocities of that instant).
  auto steady = time::IterateToConvergence(
      *solver_, u_, setup_.steady, nullptr, [&](int it, double res) {
        governor_.Update();
        if (!controls_.observers.empty()) {
          const loads::Coefficients c =
              loads::IntegrateLoads(flow_, setup_.reference, s0.alpha, 0.0);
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
  report.converged = steady->converged;
  RETURN_IF_ERROR(Record(0, s0, report));
  if (free_) {
    oscillator_->SetInitialMoment(history_.view().Channel(channel::kCm).back());
  }
  return absl::OkStatus();
}

absl::Status UnsteadyRun::Resume() {
  if (!checkpoint_) {
    return absl::InvalidArgumentError(
        "resume needs the checkpoint's path (RunControls::checkpoint_path)");
  }
  auto cp = checkpoint_->Load(flow_.CellCount(), free_, flow_.StateSize());
  if (!cp.ok()) return cp.status();
  u_ = std::move(cp->u);
  stepper_.Restore(std::move(cp->u_n), std::move(cp->u_nm1), cp->last_dt,
                   cp->stepper_steps);
  if (free_) oscillator_->Restore(cp->oscillator);
  convergence_.Restore(
      {cp->cycles_identified, std::move(cp->last_values), cp->converged});
  std::map<std::string, std::vector<double>> columns;
  for (size_t c = 0; c < cp->channel_names.size(); ++c) {
    columns[cp->channel_names[c]] = std::move(cp->channels[c]);
  }
  history_.Restore(ident::TimeHistory(std::move(cp->time), std::move(columns)));
  start_step_ = cp->step;
  return absl::OkStatus();
}

// The loads of the iterate are those of the state the last inner iteration
// started from (its residual's wall pressures); a cheap sum over the wall
// faces, so the test costs nothing next to the iteration.
bool UnsteadyRun::LoadsSettled(const loads::Coefficients& c) {
  return setup_.inner_load_tolerance <= 0.0 || load_test_.Add({c.CN, c.Cm});
}

absl::StatusOr<time::StepReport> UnsteadyRun::Advance(int step) {
  const double dt = plan_.time_step;
  const int spc = free_ ? 0 : plan_.steps_per_cycle;
  load_test_.Begin({history_.AmplitudeOf(channel::kCN, spc),
                    history_.AmplitudeOf(channel::kCm, spc)});
  stepper_.set_reference_floor(history_.ResidualFloor(spc));
  absl::StatusOr<time::StepReport> report;
  if (!free_) {
    const motion::MotionState s = PrescribedState(step * dt);
    MoveTo(s);
    time::CoupledUpdate loads_settled;
    if (setup_.inner_load_tolerance > 0.0) {
      loads_settled = [&]() {
        return LoadsSettled(
            loads::IntegrateLoads(flow_, setup_.reference, s.alpha, 0.0));
      };
    }
    report = stepper_.Step(u_, dt, loads_settled);
  } else {
    MoveTo(coupling_->Begin(dt));
    report = stepper_.Step(u_, dt, [&]() {
      const loads::Coefficients c = loads::IntegrateLoads(
          flow_, setup_.reference, coupling_->state().alpha, 0.0);
      const bool settled = coupling_->Update(c.Cm);
      MoveTo(coupling_->state());
      // Both run every iteration: the load test keeps its window.
      return LoadsSettled(c) && settled;
    });
    if (!report.ok()) {
      return absl::Status(
          report.status().code(),
          absl::StrCat(report.status().message(),
                       " (free motion: with a small motion.free.inertia a "
                       "large numerics.time_step can make the coupling "
                       "unstable; try a smaller time step)"));
    }
  }
  if (report.ok()) report->load_change = load_test_.relative_change();
  return report;
}

absl::Status UnsteadyRun::Record(int step, const motion::MotionState& s,
                                 const time::StepReport& report) {
  // The loads of the converged state (the inner iterations' last residual
  // was that of the state before their last update).
  scratch_.resize(u_.size());
  flow_.Evaluate(u_, scratch_);
  const loads::Coefficients c =
      loads::IntegrateLoads(flow_, setup_.reference, s.alpha, 0.0);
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
      {channel::kResidualDrop, report.orders_dropped},
      {channel::kInnerConverged, report.converged ? 1.0 : 0.0},
      {channel::kInitialResidual, report.initial_residual},
      {channel::kLoadChange, report.load_change}};
  if (flow_.residual(0).viscous() != nullptr) {
    const loads::Coefficients f = loads::IntegrateLoads(
        flow_, setup_.reference, s.alpha, 0.0, loads::LoadPart::kViscous);
    const std::optional<loads::WallYPlus> y_plus =
        loads::SummarizeWallYPlus(flow_);
    sample.channels.insert({{channel::kCNFriction, f.CN},
                            {channel::kCAFriction, f.CA},
                            {channel::kCmFriction, f.Cm},
                            {channel::kYPlusMax, y_plus ? y_plus->max : 0.0}});
  }
  if (setup_.grid.base_block >= 0) {
    const flow::ResidualEvaluator& base =
        flow_.residual(setup_.grid.base_block);
    const loads::Coefficients b =
        loads::IntegrateLoads(base, setup_.reference, s.alpha, 0.0);
    const loads::MeanWallPressure p = loads::IntegrateMeanWallPressure(base);
    sample.channels.insert({{channel::kCNBase, b.CN},
                            {channel::kCABase, b.CA},
                            {channel::kCmBase, b.Cm},
                            {channel::kBaseCp, p.cp},
                            {channel::kBasePressureRatio, p.ratio}});
  }
  for (StepPlugin* p : plugins_) RETURN_IF_ERROR(p->CheckSample(sample));
  history_.Append(sample);
  for (RunObserver* o : controls_.observers) o->OnStep(sample);
  std::optional<std::vector<FlowFields>> fields;
  for (RunObserver* o : controls_.observers) {
    const int every = o->SnapshotInterval();
    if (every <= 0 || step % every != 0) continue;
    if (!fields) fields = CellFields(flow_, u_);
    o->OnSnapshot(step, s.t, *fields, flow_.pose());
  }
  return absl::OkStatus();
}

void UnsteadyRun::IdentifyCycle(int cycle, CaseResult& result) {
  if (cycle < plan_.min_cycles) return;
  auto r = ident::IdentifyForced(history_.view(), spec::ForcedOptionsOf(plan_));
  if (!r.ok()) {
    // Usually a transient not yet decayed; it matters only if no later
    // cycle succeeds (Finish reports it then).
    last_identification_error_ =
        absl::StrCat("cycle ", cycle, ": ", r.status().message());
    return;
  }
  std::vector<double> values;
  for (const auto& d : r->derivatives) values.push_back(d.value);
  convergence_.Add(values);
  result.identification = *r;
  for (RunObserver* o : controls_.observers) o->OnCycle(cycle, *r);
}

void UnsteadyRun::FinishFree(CaseResult& result) const {
  ident::FreeOptions options;
  options.inertia = plan_.inertia;
  options.damping = plan_.damping;
  options.methods = plan_.methods;
  auto r = ident::IdentifyFree(history_.view(), options);
  if (!r.ok()) {
    result.warnings.push_back(
        absl::StrCat("identification failed: ", r.status().message()));
    return;
  }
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
}

void UnsteadyRun::FinishForced(CaseResult& result) {
  if (result.identification.derivatives.empty()) {
    // A resumed run that had already converged (or a cancel before the
    // next cycle): identify what the history holds.
    auto r =
        ident::IdentifyForced(history_.view(), spec::ForcedOptionsOf(plan_));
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
  result.converged = convergence_.converged();
  if (!result.converged && !result.cancelled) {
    result.warnings.push_back(absl::StrFormat(
        "not converged: the derivatives still changed by more than "
        "identification.convergence_tolerance = %g after %d cycles",
        plan_.convergence_tolerance, result.cycles));
  }
}

// The base's part: its mean loads and pressure over the analysed window,
// and for a forced motion its derivatives (IdentifyBasePart). A free
// motion's derivatives come from the motion, which the base and forebody
// make together: it has no base part.
void UnsteadyRun::FinishBase(double lo, double hi, CaseResult& result) const {
  loads::Coefficients b;
  b.CN = history_.Mean(channel::kCNBase, lo, hi);
  b.CA = history_.Mean(channel::kCABase, lo, hi);
  b.Cm = history_.Mean(channel::kCmBase, lo, hi);
  result.base_coefficients = b;
  result.base_pressure = loads::MeanWallPressure{
      history_.Mean(channel::kBaseCp, lo, hi),
      history_.Mean(channel::kBasePressureRatio, lo, hi)};
  if (free_ || result.identification.derivatives.empty()) return;
  auto r = IdentifyBasePart(history_.view(), spec::ForcedOptionsOf(plan_),
                            result.identification);
  if (!r.ok()) {
    result.warnings.push_back(absl::StrCat(
        "the base's derivatives were not identified: ", r.status().message()));
    return;
  }
  result.base_identification = *std::move(r);
}

void UnsteadyRun::Finish(CaseResult& result) {
  if (free_) {
    FinishFree(result);
  } else {
    FinishForced(result);
  }
  for (const std::string& w : result.identification.warnings) {
    result.warnings.push_back(w);
  }
  // Steps whose inner iterations stopped on the cap: the time accuracy
  // is then that of a partly converged implicit step.
  const RunHistory::CappedSteps capped =
      history_.StepsShortOf(setup_.inner_residual_drop);
  result.solves = capped.steps;
  result.unconverged_solves = capped.count;
  if (capped.count > 0) {
    result.warnings.push_back(absl::StrFormat(
        "%d of %d physical steps stopped at numerics.max_inner_iterations = "
        "%d before the inner residual dropped numerics.inner_residual_drop "
        "= %g orders and the loads settled to numerics.inner_load_tolerance "
        "= %g of their amplitude (worst %.2f orders, load change %.2g)",
        capped.count, capped.steps, setup_.max_inner_iterations,
        setup_.inner_residual_drop, setup_.inner_load_tolerance,
        capped.worst_drop, capped.worst_load_change));
  }
  // Mean coefficients over the analysed window (free: the whole record).
  const double lo = free_ ? -INFINITY : result.identification.window_start;
  const double hi = free_ ? INFINITY : result.identification.window_end;
  loads::Coefficients& c = result.coefficients;
  c.CN = history_.Mean(channel::kCN, lo, hi);
  c.CA = history_.Mean(channel::kCA, lo, hi);
  c.CY = history_.Mean(channel::kCY, lo, hi);
  c.Cl = history_.Mean(channel::kCl, lo, hi);
  c.Cm = history_.Mean(channel::kCm, lo, hi);
  c.Cn = history_.Mean(channel::kCn, lo, hi);
  c.CL = history_.Mean(channel::kCL, lo, hi);
  c.CD = history_.Mean(channel::kCD, lo, hi);
  // (A checkpoint written before the base channels has none.)
  if (setup_.grid.base_block >= 0 && history_.view().Has(channel::kCNBase)) {
    FinishBase(lo, hi, result);
  }
  result.history = history_.Release();
  result.y_plus = loads::SummarizeWallYPlus(flow_);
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
      result.history = history_.Release();
      return result;
    }
  }
  const auto started = std::chrono::steady_clock::now();
  const int spc = free_ ? 0 : plan_.steps_per_cycle;
  int step = start_step_;
  result.cycles = spc > 0 ? step / spc : 0;
  while (step < plan_.max_steps && !convergence_.converged()) {
    if (controls_.cancel != nullptr && controls_.cancel->cancelled()) {
      result.cancelled = true;
      for (StepPlugin* p : plugins_) RETURN_IF_ERROR(p->OnStop(State(step)));
      break;
    }
    ASSIGN_OR_RETURN(auto report, Advance(step + 1));
    ++step;
    if (free_) oscillator_->Accept();
    const motion::MotionState recorded =
        free_ ? oscillator_->Current()
              : PrescribedState(step * plan_.time_step);
    RETURN_IF_ERROR(Record(step, recorded, report));
    if (spc > 0 && step % spc == 0) {
      result.cycles = step / spc;
      IdentifyCycle(result.cycles, result);
    }
    for (StepPlugin* p : plugins_) RETURN_IF_ERROR(p->AfterStep(State(step)));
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
    progress.residual = report.final_residual;
    for (RunObserver* o : controls_.observers) o->OnProgress(progress);
  }
  result.steps = step;
  result.checkpoint_step = checkpoint_ ? checkpoint_->last_step() : -1;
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
