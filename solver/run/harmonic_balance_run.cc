#include "solver/run/harmonic_balance_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/flow/multi_block_flow.h"
#include "solver/ident/forced_identification.h"
#include "solver/loads/wall_y_plus.h"
#include "solver/run/base_part.h"
#include "solver/run/checkpoint.h"
#include "solver/run/checkpoint_plugin.h"
#include "solver/run/flow_model.h"
#include "solver/run/history_channels.h"
#include "solver/run/thread_governor.h"
#include "solver/status/status_macros.h"
#include "solver/time/cauchy_test.h"
#include "solver/time/harmonic_balance_solver.h"
#include "solver/time/pseudo_time.h"
#include "solver/time/solver_registry.h"
#include "solver/time/time_spectral_operator.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr int kLoadTestWindow = 5;
constexpr int kIdentifiedCycles = 2;
// The iteration part of a standard error: the change of a derivative over
// the last order of the residual's fall. Converging linearly, the error
// an order up is ten times the final one, so the change is nine times it.
constexpr double kOrderChangeToError = 1.0 / 9.0;

using CoefficientsList = std::vector<loads::Coefficients>;

double loads::Coefficients::*const kFields[] = {
    &loads::Coefficients::CN, &loads::Coefficients::CA,
    &loads::Coefficients::CY, &loads::Coefficients::Cl,
    &loads::Coefficients::Cm, &loads::Coefficients::Cn,
    &loads::Coefficients::CL, &loads::Coefficients::CD};
const char* const kFieldChannels[] = {channel::kCN, channel::kCA, channel::kCY,
                                      channel::kCl, channel::kCm, channel::kCn,
                                      channel::kCL, channel::kCD};

// The instants of one number of harmonics: each its own posed flow and
// pseudo-time solver, joined in one harmonic-balance solver.
struct Level {
  Level(int harmonics, double omega, int instants)
      : op(harmonics, omega, instants) {}
  time::TimeSpectralOperator op;
  std::vector<std::unique_ptr<flow::MultiBlockFlow>> flows;
  std::vector<motion::MotionState> states;
  std::unique_ptr<time::HarmonicBalanceSolver> solver;
  size_t state_size = 0;
};

// What a level's solve ends with.
struct LevelOutcome {
  time::ConvergenceReport convergence;
  CoefficientsList loads;
  std::optional<CoefficientsList> early_loads;  // an order of residual up
  ident::IdentificationResult identification;
  std::optional<ident::IdentificationResult> early_identification;
};

class HarmonicBalanceRun {
 public:
  HarmonicBalanceRun(const spec::FlowSetup& setup, const spec::RunPlan& plan,
                     const RunControls& controls)
      : setup_(setup),
        plan_(plan),
        controls_(controls),
        omega_(plan.reduced_frequency),
        // The motion's ramp-in lies within its first period: the periodic
        // motion is the one from the second period on.
        start_(2.0 * std::numbers::pi / plan.reduced_frequency),
        governor_(setup.threads) {}

  absl::StatusOr<CaseResult> Run();

 private:
  bool Cancelled() const {
    return controls_.cancel != nullptr && controls_.cancel->cancelled();
  }
  std::unique_ptr<Level> MakeLevel(int harmonics) const;
  absl::Status SteadyStart(Level& level, std::vector<double>& u);
  // The states `u` of the instants of `from` at those of `to`.
  static std::vector<double> Interpolate(const time::TimeSpectralOperator& from,
                                         const std::vector<double>& u,
                                         const time::TimeSpectralOperator& to);
  CoefficientsList LoadsOf(
      const Level& level, loads::LoadPart part = loads::LoadPart::kTotal) const;
  // Converges `level` from `u` until its residual is
  // numerics.steady_residual_drop orders below `reference` or its own
  // largest, whichever is larger.
  absl::StatusOr<LevelOutcome> Solve(Level& level, std::vector<double>& u,
                                     double reference);
  // Channels beyond the loads' own, by name, their values at the
  // instants.
  using Series = std::vector<std::pair<const char*, std::vector<double>>>;
  // `cycles` periods of the response from t_0: the loads' channels and
  // `extra`.
  ident::TimeHistory Reconstruct(const Level& level,
                                 const CoefficientsList& loads,
                                 const Series& extra, int cycles = 1) const;
  ident::ForcedOptions IdentificationOptions() const;
  absl::StatusOr<ident::IdentificationResult> Identify(
      const Level& level, const CoefficientsList& loads) const;
  // A wake grid's base: its channels at the instants, its means and its
  // derivatives into `result`.
  // REQUIRES: `total` is the level's identification, over
  // kIdentifiedCycles reconstructed cycles.
  Series BaseSeries(const Level& level,
                    const ident::IdentificationResult& total,
                    CaseResult& result) const;
  // The checkpoint of a finished N − 1 solve: its states, and in the
  // dual-time fields its harmonics (step), iterations (stepper_steps),
  // orders dropped (last_dt), convergence, and the reference residual of
  // the N solve (last_values[0]). A resumed run starts the N
  // solve from it exactly as an uninterrupted one does, so it is bit for
  // bit the same; the N solve itself is never checkpointed (resumed
  // half-way, its solvers' adaptive CFL would start over).
  absl::Status WriteLevelCheckpoint(const std::vector<double>& u,
                                    const HarmonicBalanceSolve& solve,
                                    double reference, int64_t cells);
  absl::StatusOr<CheckpointState> LoadLevelCheckpoint(const Level& level) const;

  const spec::FlowSetup& setup_;
  const spec::RunPlan& plan_;
  const RunControls& controls_;
  const double omega_;
  const double start_;
  ThreadGovernor governor_;
  int checkpoint_step_ = -1;
};

absl::Status HarmonicBalanceRun::WriteLevelCheckpoint(
    const std::vector<double>& u, const HarmonicBalanceSolve& solve,
    double reference, int64_t cells) {
  CheckpointState cp;
  cp.spec_fingerprint = controls_.spec_fingerprint;
  cp.cells = cells;
  cp.step = solve.harmonics;
  cp.u = u;
  cp.stepper_steps = solve.iterations;
  cp.last_dt = solve.orders_dropped;
  cp.converged = solve.converged;
  cp.last_values = {reference};
  RETURN_IF_ERROR(WriteCheckpoint(controls_.checkpoint_path, cp));
  checkpoint_step_ = solve.harmonics;
  for (RunObserver* o : controls_.observers) o->OnCheckpoint(solve.harmonics);
  return absl::OkStatus();
}

absl::StatusOr<CheckpointState> HarmonicBalanceRun::LoadLevelCheckpoint(
    const Level& level) const {
  if (controls_.checkpoint_path.empty()) {
    return absl::InvalidArgumentError(
        "resume needs the checkpoint's path (RunControls::checkpoint_path)");
  }
  const CheckpointPlugin plugin(controls_.checkpoint_path,
                                controls_.spec_fingerprint, 0, {});
  ASSIGN_OR_RETURN(CheckpointState cp,
                   plugin.Load(level.flows[0]->CellCount(), false,
                               level.state_size * level.op.instants()));
  if (cp.step != level.op.harmonics()) {
    return absl::FailedPreconditionError(absl::StrCat(
        controls_.checkpoint_path, ": the checkpoint holds ", cp.step,
        " harmonics where this run resumes from ", level.op.harmonics(),
        "; run without --resume to start over"));
  }
  return cp;
}

std::unique_ptr<Level> HarmonicBalanceRun::MakeLevel(int harmonics) const {
  // Oversampled, the same factor at every level.
  const int instants = time::TimeSpectralOperator::OversampledInstants(
      harmonics, plan_.harmonic_oversampling);
  auto level = std::make_unique<Level>(harmonics, omega_, instants);
  std::vector<std::unique_ptr<time::PseudoTimeSolver>> solvers;
  for (int j = 0; j < level->op.instants(); ++j) {
    auto flow = std::make_unique<flow::MultiBlockFlow>(
        setup_.grid.grid, setup_.moment_centre, setup_.gas, setup_.scheme,
        flow::FreestreamState(setup_.mach, setup_.gas.gamma, 0.0, setup_.beta));
    ApplyFlowModel(setup_, *flow);
    const motion::MotionState s =
        plan_.motion->At(start_ + level->op.Offset(j));
    flow->SetPose(motion::PoseOf(s, setup_.moment_centre));
    solvers.push_back(time::MakePseudoTimeSolver(setup_.inner_solver, *flow));
    level->states.push_back(s);
    level->flows.push_back(std::move(flow));
  }
  level->state_size = level->flows[0]->StateSize();
  std::vector<flow::MultiBlockFlow*> flows;
  if (level->op.oversampled()) {
    for (auto& f : level->flows) flows.push_back(f.get());
  }
  level->solver = std::make_unique<time::HarmonicBalanceSolver>(
      level->op, std::move(solvers), level->state_size, plan_.harmonic_diagonal,
      std::move(flows));
  return level;
}

absl::Status HarmonicBalanceRun::SteadyStart(Level& level,
                                             std::vector<double>& u) {
  flow::MultiBlockFlow& flow = *level.flows[0];
  std::vector<double> u0 = flow.UniformState(
      setup_.gas.ToConservative(flow.residual(0).freestream()));
  const double alpha = level.states[0].alpha;
  auto steady = time::IterateToConvergence(
      level.solver->instant(0), u0, setup_.steady, nullptr,
      [&](int it, double res) {
        governor_.Update();
        if (!controls_.observers.empty()) {
          const loads::Coefficients c =
              loads::IntegrateLoads(flow, setup_.reference, alpha, 0.0);
          for (RunObserver* o : controls_.observers) o->OnIteration(it, res, c);
        }
        return !Cancelled();
      });
  if (!steady.ok()) {
    return absl::Status(
        steady.status().code(),
        absl::StrCat("initial steady solution: ", steady.status().message()));
  }
  level.solver->instant(0).BeginStep();
  u.clear();
  for (int j = 0; j < level.op.instants(); ++j) {
    u.insert(u.end(), u0.begin(), u0.end());
  }
  return absl::OkStatus();
}

std::vector<double> HarmonicBalanceRun::Interpolate(
    const time::TimeSpectralOperator& from, const std::vector<double>& u,
    const time::TimeSpectralOperator& to) {
  const int kf = from.instants(), kt = to.instants();
  const size_t n = u.size() / kf;
  std::vector<double> out(size_t(kt) * n);
#pragma omp parallel
  {
    std::vector<double> values(kf);
#pragma omp for schedule(static)
    for (int64_t c = 0; c < int64_t(n); ++c) {
      for (int m = 0; m < kf; ++m) values[m] = u[m * n + c];
      for (int j = 0; j < kt; ++j) {
        out[j * n + c] = from.Interpolate(values, to.Offset(j));
      }
    }
  }
  return out;
}

CoefficientsList HarmonicBalanceRun::LoadsOf(const Level& level,
                                             loads::LoadPart part) const {
  CoefficientsList list;
  for (int j = 0; j < level.op.instants(); ++j) {
    list.push_back(loads::IntegrateLoads(*level.flows[j], setup_.reference,
                                         level.states[j].alpha, 0.0, part));
  }
  return list;
}

absl::StatusOr<LevelOutcome> HarmonicBalanceRun::Solve(Level& level,
                                                       std::vector<double>& u,
                                                       double reference) {
  time::PseudoTimeControls controls = setup_.steady;
  // From a converged flow: no ramp.
  controls.cfl_ramp_iterations = 0;
  controls.reference_residual = reference;
  LevelOutcome outcome;
  time::CauchyTest load_test(kLoadTestWindow, setup_.inner_load_tolerance);
  std::vector<double> scales;
  // What the drop is measured from (IterateToConvergence's rule).
  double largest = reference;
  const int k = level.op.instants();
  auto coupled = [&]() {
    if (setup_.inner_load_tolerance <= 0.0) return true;
    const CoefficientsList c = LoadsOf(level);
    // The scales are the oscillation's half ranges over the instants,
    // which grow from zero as the start (one steady flow) gives way: the
    // window starts over while they still move.
    std::vector<double> values;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const loads::Coefficients& x : c) {
      values.push_back(x.CN);
      values.push_back(x.Cm);
      lo[0] = std::min(lo[0], x.CN), hi[0] = std::max(hi[0], x.CN);
      lo[1] = std::min(lo[1], x.Cm), hi[1] = std::max(hi[1], x.Cm);
    }
    const std::vector<double> now = {0.5 * (hi[0] - lo[0]),
                                     0.5 * (hi[1] - lo[1])};
    bool moved = scales.empty();
    for (size_t i = 0; i < scales.size() && !moved; ++i) {
      moved = std::abs(now[i] - scales[i]) > 0.1 * scales[i];
    }
    if (moved) {
      scales = now;
      std::vector<double> per_output;
      for (int j = 0; j < k; ++j)
        per_output.insert(per_output.end(), now.begin(), now.end());
      load_test.Begin(per_output);
    }
    return load_test.Add(values);
  };
  const auto observer = [&](int it, double res) {
    governor_.Update();
    largest = std::max(largest, res);
    if (!outcome.early_loads && largest > 0.0 &&
        std::log10(largest / res) >= controls.residual_drop - 1.0) {
      outcome.early_loads = LoadsOf(level);
    }
    if (!controls_.observers.empty()) {
      const loads::Coefficients c = loads::IntegrateLoads(
          *level.flows[0], setup_.reference, level.states[0].alpha, 0.0);
      for (RunObserver* o : controls_.observers) o->OnIteration(it, res, c);
    }
    return !Cancelled();
  };
  auto report = time::IterateToConvergence(*level.solver, u, controls, nullptr,
                                           observer, coupled);
  if (!report.ok()) {
    return absl::Status(
        report.status().code(),
        absl::StrFormat("harmonic balance with %d harmonics: %s",
                        level.op.harmonics(), report.status().message()));
  }
  outcome.convergence = *report;
  // The loads of the converged states: the last iteration's wall pressures
  // were those of the states before its update.
  RETURN_IF_ERROR(level.solver->ResidualNorm(u, nullptr).status());
  outcome.loads = LoadsOf(level);
  return outcome;
}

// One channel of a list of coefficients.
std::vector<double> Field(const CoefficientsList& list,
                          double loads::Coefficients::*field) {
  std::vector<double> values;
  for (const loads::Coefficients& c : list) values.push_back(c.*field);
  return values;
}

ident::TimeHistory HarmonicBalanceRun::Reconstruct(
    const Level& level, const CoefficientsList& loads, const Series& extra,
    int cycles) const {
  const int m = kReconstructedSamplesPerCycle;
  const double period = level.op.period();
  std::vector<double> t;
  std::map<std::string, std::vector<double>> columns;
  // Each reconstructed channel and its values at the instants.
  Series series;
  for (size_t f = 0; f < std::size(kFields); ++f) {
    series.emplace_back(kFieldChannels[f], Field(loads, kFields[f]));
  }
  series.insert(series.end(), extra.begin(), extra.end());
  for (int i = 0; i <= m * cycles; ++i) {
    const double offset = period * i / m;
    const motion::MotionState s = plan_.motion->At(start_ + offset);
    t.push_back(s.t);
    columns[channel::kAlphaDeg].push_back(s.alpha * kRadToDeg);
    columns[channel::kThetaDeg].push_back(s.theta * kRadToDeg);
    columns[channel::kQ].push_back(s.q);
    columns[channel::kZ].push_back(s.z);
    for (const auto& [name, values] : series) {
      columns[name].push_back(level.op.Interpolate(values, offset));
    }
  }
  return ident::TimeHistory(std::move(t), std::move(columns));
}

ident::ForcedOptions HarmonicBalanceRun::IdentificationOptions() const {
  ident::ForcedOptions options = spec::ForcedOptionsOf(plan_);
  // Whole periodic cycles, no transient. Two: over one, the chirp-z
  // transform's main lobe is as wide as the band it searches for the
  // peak, and it reports a response not locked to the forcing.
  options.transient_cycles = 0;
  options.min_cycles = kIdentifiedCycles;
  return options;
}

absl::StatusOr<ident::IdentificationResult> HarmonicBalanceRun::Identify(
    const Level& level, const CoefficientsList& loads) const {
  return ident::IdentifyForced(Reconstruct(level, loads, {}, kIdentifiedCycles),
                               IdentificationOptions());
}

HarmonicBalanceRun::Series HarmonicBalanceRun::BaseSeries(
    const Level& level, const ident::IdentificationResult& total,
    CaseResult& result) const {
  const int base = setup_.grid.base_block;
  const int k = level.op.instants();
  CoefficientsList loads;
  std::vector<double> cp, ratio;
  loads::Coefficients mean;
  loads::MeanWallPressure pressure{0.0, 0.0};
  for (int j = 0; j < k; ++j) {
    const flow::ResidualEvaluator& wall = level.flows[j]->residual(base);
    loads.push_back(loads::IntegrateLoads(wall, setup_.reference,
                                          level.states[j].alpha, 0.0));
    const loads::MeanWallPressure p = loads::IntegrateMeanWallPressure(wall);
    cp.push_back(p.cp);
    ratio.push_back(p.ratio);
    mean.CN += loads.back().CN / k;
    mean.CA += loads.back().CA / k;
    mean.Cm += loads.back().Cm / k;
    pressure.cp += p.cp / k;
    pressure.ratio += p.ratio / k;
  }
  result.base_coefficients = mean;
  result.base_pressure = pressure;
  Series series = {{channel::kCNBase, Field(loads, &loads::Coefficients::CN)},
                   {channel::kCABase, Field(loads, &loads::Coefficients::CA)},
                   {channel::kCmBase, Field(loads, &loads::Coefficients::Cm)},
                   {channel::kBaseCp, cp},
                   {channel::kBasePressureRatio, ratio}};
  auto r = IdentifyBasePart(Reconstruct(level, CoefficientsList(size_t(k)),
                                        series, kIdentifiedCycles),
                            IdentificationOptions(), total);
  if (r.ok()) {
    result.base_identification = *std::move(r);
  } else {
    result.warnings.push_back(absl::StrCat(
        "the base's derivatives were not identified: ", r.status().message()));
  }
  return series;
}

// sqrt(Σ x²) of the parts of a standard error.
double Quadrature(std::initializer_list<double> parts) {
  double s = 0.0;
  for (double p : parts) s += p * p;
  return std::sqrt(s);
}

const ident::IdentifiedDerivative* Find(const ident::IdentificationResult& r,
                                        const ident::IdentifiedDerivative& d) {
  for (const auto& x : r.derivatives) {
    if (x.name == d.name && x.method == d.method) return &x;
  }
  return nullptr;
}

absl::StatusOr<CaseResult> HarmonicBalanceRun::Run() {
  CaseResult result;
  result.kind = plan_.kind;
  result.warnings = plan_.warnings;
  const auto started = std::chrono::steady_clock::now();
  const int n = plan_.harmonics;
  // The progress counts the solves (N − 1 and N, or the one of N = 1).
  const int first = n >= 2 ? n - 1 : n;
  const int levels = n - first + 1;
  std::unique_ptr<Level> level = MakeLevel(first);
  std::vector<double> u;
  std::optional<ident::IdentificationResult> previous;
  double reference = 0.0;  // the largest residual of the solves so far
  int resume_at = first;
  if (controls_.resume && first < n) {
    ASSIGN_OR_RETURN(CheckpointState cp, LoadLevelCheckpoint(*level));
    u = std::move(cp.u);
    if (!cp.last_values.empty()) reference = cp.last_values[0];
    RETURN_IF_ERROR(level->solver->ResidualNorm(u, nullptr).status());
    auto identified = Identify(*level, LoadsOf(*level));
    if (!identified.ok()) return identified.status();
    previous = *identified;
    result.harmonic_balance.push_back({first, cp.stepper_steps, cp.last_dt,
                                       cp.converged, identified->derivatives});
    ++result.solves;
    if (!cp.converged) ++result.unconverged_solves;
    result.warnings.push_back(absl::StrFormat(
        "resumed from the checkpoint of the %d-harmonic solve", first));
    checkpoint_step_ = first;
    resume_at = first + 1;
  } else {
    if (controls_.resume) {
      result.warnings.push_back(
          "nothing to resume: a one-harmonic balance is one solve and keeps "
          "no checkpoint; it ran from the start");
    }
    RETURN_IF_ERROR(SteadyStart(*level, u));
    if (Cancelled()) {
      result.cancelled = true;
      return result;
    }
  }
  LevelOutcome outcome;
  for (int h = resume_at; h <= n; ++h) {
    if (h != level->op.harmonics()) {
      // The N − 1 instants go before the N ones are made: at most one
      // level's flows and solvers are held.
      const time::TimeSpectralOperator coarser = level->op;
      level.reset();
      level = MakeLevel(h);
      u = Interpolate(coarser, u, level->op);
    }
    ASSIGN_OR_RETURN(outcome, Solve(*level, u, reference));
    // The N solve starts close to its solution: measured from its own
    // first residual, its drop would ask for a far smaller residual than
    // the N − 1 solve reached from the steady flow (on the 172k-cell ANSR
    // grid it started 4 orders down). Both are held to the same residual.
    reference = std::max(reference, outcome.convergence.initial_residual);
    ++result.solves;
    if (!outcome.convergence.converged) ++result.unconverged_solves;
    result.harmonic_balance.push_back({h,
                                       outcome.convergence.iterations,
                                       outcome.convergence.orders_dropped,
                                       outcome.convergence.converged,
                                       {}});
    if (Cancelled()) {
      result.cancelled = true;
      result.checkpoint_step = checkpoint_step_;
      return result;
    }
    auto identified = Identify(*level, outcome.loads);
    if (!identified.ok()) {
      result.warnings.push_back(absl::StrCat("identification failed: ",
                                             identified.status().message()));
      break;
    }
    outcome.identification = *identified;
    result.harmonic_balance.back().derivatives = identified->derivatives;
    if (outcome.early_loads) {
      auto early = Identify(*level, *outcome.early_loads);
      if (early.ok()) outcome.early_identification = *early;
    }
    for (RunObserver* o : controls_.observers) o->OnCycle(h, *identified);
    RunProgress progress;
    progress.step = h - first + 1;
    progress.max_steps = levels;
    progress.cycle = 0;
    progress.percent = 100.0 * progress.step / levels;
    progress.elapsed_s = std::chrono::duration<double>(
                             std::chrono::steady_clock::now() - started)
                             .count();
    progress.residual = outcome.convergence.final_residual;
    for (RunObserver* o : controls_.observers) o->OnProgress(progress);
    if (h < n) {
      previous = outcome.identification;
      if (!controls_.checkpoint_path.empty()) {
        RETURN_IF_ERROR(WriteLevelCheckpoint(u, result.harmonic_balance.back(),
                                             reference,
                                             level->flows[0]->CellCount()));
      }
    }
  }
  if (outcome.identification.derivatives.empty()) return result;
  result.identification = outcome.identification;
  for (auto& d : result.identification.derivatives) {
    const ident::IdentifiedDerivative* coarser =
        previous ? Find(*previous, d) : nullptr;
    const double truncation =
        coarser ? std::abs(d.value - coarser->value) : 0.0;
    const ident::IdentifiedDerivative* early =
        outcome.early_identification ? Find(*outcome.early_identification, d)
                                     : nullptr;
    const double iteration =
        early ? kOrderChangeToError * std::abs(d.value - early->value) : 0.0;
    d.std_error = Quadrature({d.std_error, truncation, iteration});
  }
  result.converged = result.unconverged_solves == 0;
  if (!result.converged) {
    result.warnings.push_back(absl::StrFormat(
        "the harmonic balance with %d harmonics stopped at "
        "numerics.steady_max_iterations = %d, %.2f orders down of "
        "numerics.steady_residual_drop = %g",
        level->op.harmonics(), setup_.steady.max_iterations,
        outcome.convergence.orders_dropped, setup_.steady.residual_drop));
  }
  for (const std::string& w : result.identification.warnings) {
    result.warnings.push_back(w);
  }
  const bool viscous = level->flows[0]->residual(0).viscous() != nullptr;
  Series extra;
  if (viscous) {
    const CoefficientsList friction =
        LoadsOf(*level, loads::LoadPart::kViscous);
    extra = {{channel::kCNFriction, Field(friction, &loads::Coefficients::CN)},
             {channel::kCAFriction, Field(friction, &loads::Coefficients::CA)},
             {channel::kCmFriction, Field(friction, &loads::Coefficients::Cm)}};
  }
  if (setup_.grid.base_block >= 0) {
    const Series base = BaseSeries(*level, outcome.identification, result);
    extra.insert(extra.end(), base.begin(), base.end());
  }
  result.history = Reconstruct(*level, outcome.loads, extra);
  // The observers (the daemon's store, the CLI) see the reconstruction as
  // the run's steps: the sample index for the step number.
  const ident::TimeHistory& h = result.history;
  for (size_t i = 0; i < h.size(); ++i) {
    StepSample sample;
    sample.step = int(i);
    sample.t = h.time()[i];
    for (const std::string& name : h.ChannelNames()) {
      sample.channels[name] = h.Channel(name)[i];
    }
    for (RunObserver* o : controls_.observers) o->OnStep(sample);
  }
  // The mean over the period is the instants' mean.
  for (size_t f = 0; f < std::size(kFields); ++f) {
    double mean = 0.0;
    for (const loads::Coefficients& c : outcome.loads) mean += c.*kFields[f];
    result.coefficients.*kFields[f] = mean / outcome.loads.size();
  }
  result.y_plus = loads::SummarizeWallYPlus(*level->flows[0]);
  result.steps = 0;
  result.cycles = 1;
  result.checkpoint_step = checkpoint_step_;
  return result;
}

}  // namespace

absl::StatusOr<CaseResult> RunHarmonicBalance(const spec::FlowSetup& setup,
                                              const spec::RunPlan& plan,
                                              const RunControls& controls) {
#ifdef _OPENMP
  if (setup.threads > 0) omp_set_num_threads(setup.threads);
#endif
  HarmonicBalanceRun run(setup, plan, controls);
  return run.Run();
}

}  // namespace dynderiv::run
