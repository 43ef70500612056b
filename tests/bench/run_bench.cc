// The cost of a forced-pitch case: physical steps of the ANSR 5-caliber
// case on its default grid (cases/ansr/ansr_5cal_cg3_pitch.json, 64 × 48 ×
// 56 = 172 032 cells, 48 steps per cycle, up to 60 inner iterations a
// step) through the runner, from a nearly uniform start, so every step runs
// its full inner iterations (as the steps of a developed run do: they stop
// on the cap, not on the drop). Cost per cycle = steps_per_cycle × the time
// per step. Argument: threads. Read the numbers; tests never assert them.
#include <benchmark/benchmark.h>

#include <string>

#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

void BM_ForcedPitchSteps(benchmark::State& state) {
  auto spec = spec::ReadCaseFile(std::string(DYNDERIV_SOURCE_DIR) +
                                 "/cases/ansr/ansr_5cal_cg3_pitch.json");
  if (!spec.ok()) {
    state.SkipWithError(std::string(spec.status().message()).c_str());
    return;
  }
  spec->mutable_numerics()->set_steady_max_iterations(1);
  auto setup = test::ResolvedFlow(*spec);
  auto plan = test::ResolvedPlan(*spec);
  if (!setup.ok() || !plan.ok()) {
    state.SkipWithError("case setup failed");
    return;
  }
  setup->threads = static_cast<int>(state.range(0));
  constexpr int kSteps = 3;
  plan->max_steps = kSteps;
  int inner = 0;
  for (auto _ : state) {
    auto result = run::RunCase(*setup, *plan, run::RunControls());
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    const auto& its = result->history.Channel("inner_iterations");
    for (size_t n = 1; n < its.size(); ++n) inner += int(its[n]);
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.counters["cells"] = double(setup->grid.grid.CellCount());
  state.counters["inner_per_step"] =
      double(inner) / double(state.iterations() * kSteps);
  state.counters["s_per_cycle"] = benchmark::Counter(
      double(state.iterations() * kSteps) / plan->steps_per_cycle,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForcedPitchSteps)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace dynderiv

BENCHMARK_MAIN();
