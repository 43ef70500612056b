// Identification throughput. Read the numbers; tests never assert them.
#include <benchmark/benchmark.h>

#include "solver/ident/forced_identification.h"
#include "solver/ident/free_identification.h"
#include "solver/spec/run_plan.h"
#include "tests/support/synthetic_history.h"

namespace dynderiv {
namespace {

void BM_ForcedAllMethods(benchmark::State& state) {
  testing::ForcedSignal s;
  s.cycles = 8;
  s.samples_per_cycle = static_cast<int>(state.range(0));
  s.noise = 0.01;
  const ident::TimeHistory h = testing::MakeForcedHistory(s);
  ident::ForcedOptions o = dynderiv::spec::DefaultForcedOptions();
  for (auto _ : state) {
    auto r = ident::IdentifyForced(h, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * h.size());
}
BENCHMARK(BM_ForcedAllMethods)->Arg(60)->Arg(200)->Arg(1000);

void BM_FreeAllMethods(benchmark::State& state) {
  testing::FreeSignal s;
  s.samples = static_cast<int>(state.range(0));
  s.noise = 0.01;
  const ident::TimeHistory h = testing::MakeFreeHistory(s);
  ident::FreeOptions o{s.inertia, s.damping, {}};
  for (auto _ : state) {
    auto r = ident::IdentifyFree(h, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * h.size());
}
BENCHMARK(BM_FreeAllMethods)->Arg(1500)->Arg(10000);

}  // namespace
}  // namespace dynderiv

BENCHMARK_MAIN();
