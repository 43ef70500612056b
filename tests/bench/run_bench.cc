// The cost of a forced-pitch case: physical steps of the ANSR 5-caliber
// case on its default grid (cases/ansr/ansr_5cal_cg3_pitch.json, 64 × 48 ×
// 56 = 172 032 cells, 48 steps per cycle, up to the default 40 line
// iterations a step) through the runner, from a nearly uniform start, so
// every step runs to the cap: the cost of a capped step. Argument:
// threads. Read the numbers; tests never assert them.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>

#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

// A case file's setup and plan without its steady start (from a nearly
// uniform start every step runs its inner iterations in full), on
// state.range(0) threads for `steps` physical steps; false, with the
// benchmark marked skipped, when the case does not resolve.
bool LoadCase(benchmark::State& state, const char* path, int steps,
              spec::FlowSetup* setup, spec::RunPlan* plan,
              const std::function<void(v1::CaseSpec&)>& edit = nullptr) {
  auto spec = spec::ReadCaseFile(std::string(DYNDERIV_SOURCE_DIR) + path);
  if (!spec.ok()) {
    state.SkipWithError(std::string(spec.status().message()).c_str());
    return false;
  }
  spec->mutable_numerics()->set_steady_max_iterations(1);
  if (edit) edit(*spec);
  auto resolved_setup = test::ResolvedFlow(*spec);
  auto resolved_plan = test::ResolvedPlan(*spec);
  if (!resolved_setup.ok() || !resolved_plan.ok()) {
    state.SkipWithError("case setup failed");
    return false;
  }
  *setup = *std::move(resolved_setup);
  *plan = *std::move(resolved_plan);
  setup->threads = static_cast<int>(state.range(0));
  plan->max_steps = steps;
  return true;
}

// The relaxation every default step runs first (newton_krylov begins each
// step with it). From a nearly uniform start no step can meet its target,
// so the default would hand each to Newton at once, which real steps
// rarely need: these benchmarks time the line iterations, and
// BM_StepToFourOrders and flow_bench the Newton ones.
void LineIterationsOnly(v1::CaseSpec& spec) {
  spec.mutable_numerics()->set_inner_solver("line_implicit");
}

// The whole run, or nothing with the benchmark marked skipped.
std::optional<run::CaseResult> RunOrSkip(benchmark::State& state,
                                         const spec::FlowSetup& setup,
                                         const spec::RunPlan& plan) {
  auto result = run::RunCase(setup, plan, run::RunControls());
  if (!result.ok()) {
    state.SkipWithError(std::string(result.status().message()).c_str());
    return std::nullopt;
  }
  return *std::move(result);
}

void BM_ForcedPitchSteps(benchmark::State& state) {
  constexpr int kSteps = 3;
  spec::FlowSetup setup;
  spec::RunPlan plan;
  if (!LoadCase(state, "/cases/ansr/ansr_5cal_cg3_pitch.json", kSteps, &setup,
                &plan, LineIterationsOnly)) {
    return;
  }
  int inner = 0;
  for (auto _ : state) {
    auto result = RunOrSkip(state, setup, plan);
    if (!result) return;
    const auto& its = result->history.Channel("inner_iterations");
    for (size_t n = 1; n < its.size(); ++n) inner += int(its[n]);
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.counters["cells"] = double(setup.grid.grid.CellCount());
  state.counters["inner_per_step"] =
      double(inner) / double(state.iterations() * kSteps);
  state.counters["s_per_cycle"] = benchmark::Counter(
      double(state.iterations() * kSteps) / plan.steps_per_cycle,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForcedPitchSteps)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// The convergence rate: how many inner iterations a physical step
// takes to drop 4 orders (from R*(Uⁿ), the residual test alone), after a
// steady start converged 3 orders, on the ANSR 5-caliber case (grid 1:
// cases/ansr/ansr_5cal_cg3_pitch.json, 172 032 cells, wall spacing
// 0.001 d; run by hand, minutes) or its coarse twin (grid 0:
// cases/demo.json, 20 480 cells, 0.004 d; the CI smoke run). Arguments:
// grid, the inner solver (0 = line_implicit, 1 = newton_krylov), threads.
// Counters: the iterations of steps 1–3 (step 1 starts from Uⁿ, the others
// from the extrapolation) and the orders each dropped (a step at the cap
// of 60 dropped less than 4).
void BM_StepToFourOrders(benchmark::State& state) {
  constexpr int kSteps = 3;
  spec::FlowSetup setup;
  spec::RunPlan plan;
  const bool newton = state.range(1) == 1;
  auto edit = [newton](v1::CaseSpec& spec) {
    v1::NumericsSpec* n = spec.mutable_numerics();
    n->set_inner_solver(newton ? "newton_krylov" : "line_implicit");
    n->set_steady_max_iterations(400);
    n->set_steady_residual_drop(3);
    n->set_inner_residual_drop(4);
    n->set_max_inner_iterations(60);
    n->set_inner_load_tolerance(0);
  };
  const char* path = state.range(0) == 1
                         ? "/cases/ansr/ansr_5cal_cg3_pitch.json"
                         : "/cases/demo.json";
  if (!LoadCase(state, path, kSteps, &setup, &plan, edit)) return;
  setup.threads = static_cast<int>(state.range(2));
  for (auto _ : state) {
    auto result = RunOrSkip(state, setup, plan);
    if (!result) return;
    const auto& its = result->history.Channel("inner_iterations");
    const auto& drop = result->history.Channel("residual_drop");
    for (size_t n = 1; n < its.size() && n <= size_t(kSteps); ++n) {
      state.counters["its_step" + std::to_string(n)] = its[n];
      state.counters["orders_step" + std::to_string(n)] = drop[n];
    }
  }
}
BENCHMARK(BM_StepToFourOrders)
    ->ArgNames({"grid", "newton_krylov", "threads"})
    ->Args({0, 0, 2})
    ->Args({0, 1, 2})
    ->Args({1, 0, 2})
    ->Args({1, 1, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// A process that keeps one core busy until destroyed (a shared machine:
// another user's job). A child process, not a thread, so that the solver's
// OpenMP runtime cannot know about it.
class BusyCore {
 public:
  BusyCore() : pid_(fork()) {
    if (pid_ == 0) {
      unsigned long spin = 0;
      for (;;) benchmark::DoNotOptimize(++spin);
    }
  }
  ~BusyCore() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  BusyCore(const BusyCore&) = delete;
  BusyCore& operator=(const BusyCore&) = delete;

 private:
  pid_t pid_;
};

// Physical steps of the demo case (cases/demo.json: the ANSR at 20 480
// cells, line iterations) on a quiet machine and with one
// core kept busy by another process. Arguments: threads, busy (0/1). On
// the 2-core machine, 2 threads with a busy core must be no slower than 1
// (issue 14): the line solves synchronize twice per colour, not per plane.
void BM_DemoStepsOnASharedMachine(benchmark::State& state) {
  constexpr int kSteps = 6;
  spec::FlowSetup setup;
  spec::RunPlan plan;
  if (!LoadCase(state, "/cases/demo.json", kSteps, &setup, &plan,
                LineIterationsOnly)) {
    return;
  }
  std::optional<BusyCore> busy;
  if (state.range(1) != 0) busy.emplace();
  for (auto _ : state) {
    auto result = RunOrSkip(state, setup, plan);
    if (!result) return;
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.counters["s_per_step"] = benchmark::Counter(
      double(state.iterations() * kSteps),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DemoStepsOnASharedMachine)
    ->ArgNames({"threads", "busy"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// Time to derivative of the Basic Finner at Mach 2.375 (issue 17): the
// whole case, steady start included, on a grid level of
// docs/basic_finner_study.py (0: 48 × 16 × 40, 30 720 cells; 1: 72 × 24 ×
// 60, 103 680 cells), 32 steps per cycle, two or three cycles. Arguments:
// grid, threads. Counters: the damping sum and Cmα of the run. CI's smoke
// run takes grid 0 for four steps only (no derivative).
void BM_BasicFinnerTimeToDerivative(benchmark::State& state) {
  auto spec = spec::ReadCaseFile(
      std::string(DYNDERIV_SOURCE_DIR) +
      "/cases/basic_finner/basic_finner_m2.375_k0.1_pitch.json");
  if (!spec.ok()) {
    state.SkipWithError(std::string(spec.status().message()).c_str());
    return;
  }
  const double scale = state.range(0) == 0 ? 1.0 : 1.5;
  v1::GridSpec& g = *spec->mutable_grid();
  g.set_axial(uint32_t(std::lround(48 * scale)));
  g.set_circumferential(uint32_t(std::lround(16 * scale)));
  g.set_normal(uint32_t(std::lround(40 * scale)));
  g.set_wall_spacing(0.004 / scale);
  g.set_growth_limit(1.2);
  spec->mutable_numerics()->set_steps_per_cycle(32);
  spec->mutable_identification()->set_max_cycles(3);
  auto setup = test::ResolvedFlow(*spec);
  auto plan = test::ResolvedPlan(*spec);
  if (!setup.ok() || !plan.ok()) {
    state.SkipWithError("case setup failed");
    return;
  }
  setup->threads = static_cast<int>(state.range(1));
  const bool smoke = std::getenv("DYNDERIV_BENCH_SMOKE") != nullptr;
  if (smoke) plan->max_steps = 4;
  for (auto _ : state) {
    auto result = RunOrSkip(state, *setup, *plan);
    if (!result) return;
    state.counters["steps"] = double(result->history.size());
    for (const auto& d : result->identification.derivatives) {
      if (d.method != "integral") continue;
      if (d.name == "Cm_q_plus_alphadot") state.counters["Cmq_Cmad"] = d.value;
      if (d.name == "Cm_alpha") state.counters["Cm_alpha"] = d.value;
    }
  }
  state.counters["cells"] = double(setup->grid.grid.CellCount());
}
BENCHMARK(BM_BasicFinnerTimeToDerivative)
    ->ArgNames({"grid", "threads"})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// Time to derivative by harmonic balance against dual time (issue 18), the
// same case file, steady start included: grid 0 is the ANSR demo
// (cases/demo.json, 40 × 16 × 32 = 20 480 cells), grid 1 the 172k-cell
// ANSR case (cases/ansr/ansr_5cal_cg3_pitch.json). Method 0 is dual time
// converged to the harmonic balance's accuracy — 64 steps a cycle, inner
// iterations 5 orders down, the first cycle discarded, two more analysed
// (at the case's 32 steps BDF2's phase error alone is 1–3 % of the
// damping, docs/harmonic_balance.md) — methods 1 and 2 the harmonic
// balance with N = 1 and 2 (2 solves N − 1 then N), methods 3 and 4 the
// same oversampled twice (numerics.harmonic_oversampling 2: 7 instants for
// N = 1, 11 for N = 2), the dealiased form. Counters: the damping
// sum and Cmα of the run, and the peak resident memory per cell of the
// process (run one benchmark per process for it to be that one's).
void BM_TimeToDerivativeByMethod(benchmark::State& state) {
  const bool ansr = state.range(0) == 1;
  auto spec = spec::ReadCaseFile(
      std::string(DYNDERIV_SOURCE_DIR) +
      (ansr ? "/cases/ansr/ansr_5cal_cg3_pitch.json" : "/cases/demo.json"));
  if (!spec.ok()) {
    state.SkipWithError(std::string(spec.status().message()).c_str());
    return;
  }
  const int method = int(state.range(1));
  const bool smoke = std::getenv("DYNDERIV_BENCH_SMOKE") != nullptr;
  v1::NumericsSpec& n = *spec->mutable_numerics();
  if (method == 0) {
    n.set_steps_per_cycle(64);
    n.set_inner_residual_drop(5);
    n.set_max_inner_iterations(200);
    v1::IdentificationSpec& id = *spec->mutable_identification();
    id.set_transient_cycles(1);
    id.set_min_cycles(1);
    id.set_max_cycles(3);
  } else {
    n.clear_steps_per_cycle();
    n.set_time_method("harmonic_balance");
    n.set_harmonics(uint32_t(method > 2 ? method - 2 : method));
    if (method > 2) n.set_harmonic_oversampling(2.0);
  }
  if (smoke) n.set_steady_max_iterations(3);
  auto setup = test::ResolvedFlow(*spec);
  auto plan = test::ResolvedPlan(*spec);
  if (!setup.ok() || !plan.ok()) {
    state.SkipWithError("case setup failed");
    return;
  }
  setup->threads = static_cast<int>(state.range(2));
  if (smoke && method == 0) plan->max_steps = 2;
  for (auto _ : state) {
    auto result = RunOrSkip(state, *setup, *plan);
    if (!result) return;
    for (const auto& d : result->identification.derivatives) {
      if (d.method != "integral") continue;
      if (d.name == "Cm_q_plus_alphadot") state.counters["Cmq_Cmad"] = d.value;
      if (d.name == "Cm_alpha") state.counters["Cm_alpha"] = d.value;
      if (d.name == "CN_q_plus_alphadot") {
        state.counters["CNq_CNad"] = d.value;
      }
    }
    int iterations = 0;
    for (const auto& s : result->harmonic_balance) iterations += s.iterations;
    state.counters["hb_iterations"] = iterations;
    state.counters["steps"] = result->steps;
  }
  const double cells = double(setup->grid.grid.CellCount());
  state.counters["cells"] = cells;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_bytes_per_cell"] = 1024.0 * usage.ru_maxrss / cells;
}
BENCHMARK(BM_TimeToDerivativeByMethod)
    ->ArgNames({"grid", "method", "threads"})
    ->Args({0, 0, 2})
    ->Args({0, 1, 2})
    ->Args({0, 2, 2})
    ->Args({0, 3, 2})
    ->Args({0, 4, 2})
    ->Args({1, 0, 2})
    ->Args({1, 1, 2})
    ->Args({1, 2, 2})
    ->Args({1, 4, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace dynderiv

BENCHMARK_MAIN();
