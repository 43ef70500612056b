// Flow-solver throughput: one inner iteration (residual with boundary
// conditions, second-order fluxes, the relaxation and the update) on the
// 131 072-cell (64 × 32 × 64) half-body grid of the ANSR 9-caliber case at
// Mach 2.5, after 20 warm-up LU-SGS iterations. Arguments: scheme (0 = nnd,
// 1 = roe, 2 = roe with numerics.carbuncle_fix), threads, and the
// inner solver: 0 = LU-SGS, 1 = line-implicit with the operator rebuilt every
// iteration, 2 = line-implicit with the default numerics.operator_refresh of 10
// (the cost of a typical inner iteration), 3 = Newton–Krylov on the defaults of
// its fields (one Newton iteration: its FGMRES solve of up to 10
// Jacobian-vector products, each a residual evaluation and a preconditioning;
// krylov_per_iteration says how many it took); and the flow model: 0 = Euler, 1
// = laminar Navier–Stokes at Re = 1e5 per diameter (viscous fluxes, no-slip
// walls, the thin-layer viscous Jacobians in the operator), 2 = RANS with
// Spalart–Allmaras at the same Re (the eddy viscosity in the fluxes, and each
// iteration's ν̃ step of the segregated solver). bytes_per_cell is the resident
// memory of the grid, the residual and the solver together. Read the numbers;
// tests never assert them.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "solver/flow/flow_block.h"
#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/flow/wall_distance.h"
#include "solver/grid/block_split.h"
#include "solver/spec/flow_setup.h"
#include "solver/time/lu_sgs.h"
#include "solver/time/multi_block_solver.h"
#include "solver/time/solver_registry.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

struct Solver {
  spec::FlowSetup setup;
  std::unique_ptr<flow::FlowBlock> block;
  std::unique_ptr<flow::ResidualEvaluator> residual;
  std::unique_ptr<time::PseudoTimeSolver> relaxation;
  std::vector<double> u;
};

// The ANSR 9-caliber half body at Mach 2.5 on an axial × circumferential
// × normal grid.
v1::CaseSpec AnsrNineCalibers(int axial, int circumferential, int normal) {
  v1::CaseSpec spec;
  auto* body = spec.mutable_geometry()->mutable_ogive_cylinder();
  body->set_diameter(1.0);
  body->set_nose_length_calibers(3.0);
  body->set_total_length_calibers(9.0);
  auto* g = spec.mutable_grid();
  g->set_axial(axial);
  g->set_circumferential(circumferential);
  g->set_normal(normal);
  g->set_half_body(true);
  g->set_wall_spacing(2e-3);
  spec.mutable_flow()->set_mach(2.5);
  return spec;
}

std::unique_ptr<Solver> MakeSolver(int scheme, int method, int model) {
  v1::CaseSpec spec = AnsrNineCalibers(64, 32, 64);
  if (model > 0) {
    spec.mutable_flow()->set_model(model == 2 ? v1::FlowSpec::RANS_SA
                                              : v1::FlowSpec::LAMINAR);
    // Re = 1e5: the grid's 2e-3 first cell is y+ = 6.5 by the flat-plate
    // estimate (at 1e6 it would be 36, refused above 30). The cost of an
    // iteration does not depend on Re.
    spec.mutable_flow()->set_reynolds(1e5);
  }
  spec.mutable_numerics()->set_scheme(scheme == 0 ? "nnd" : "roe");
  if (scheme == 2) spec.mutable_numerics()->set_carbuncle_fix(true);
  auto s = std::make_unique<Solver>();
  s->setup = *test::ResolvedFlow(spec);
  const auto& grid = s->setup.grid.grid;
  s->block = std::make_unique<flow::FlowBlock>(grid.blocks[0], grid.patches,
                                               s->setup.moment_centre);
  const flow::Primitive inf =
      flow::FreestreamState(2.5, s->setup.gas.gamma, 0.0, 0.0);
  s->residual = std::make_unique<flow::ResidualEvaluator>(
      *s->block, s->setup.gas, s->setup.scheme, inf);
  if (s->setup.viscous) s->residual->SetViscous(*s->setup.viscous);
  if (s->setup.turbulent) {
    s->residual->SetTurbulence(flow::WallDistance(grid.blocks[0], *s->block));
  }
  s->u = s->residual->UniformState(s->setup.gas.ToConservative(inf));
  {
    time::LuSgsSolver warm_up(*s->residual);
    for (int it = 0; it < 20; ++it) (void)warm_up.Iterate(s->u, 2.0, nullptr);
  }
  time::InnerSolverOptions options;
  options.method = method == 0 ? time::InnerSolverOptions::Method::kLuSgs
                   : method == 3
                       ? time::InnerSolverOptions::Method::kNewtonKrylov
                       : time::InnerSolverOptions::Method::kLineImplicit;
  options.newton_krylov.krylov_dimension = 10;
  options.newton_krylov.cfl_growth = 1.0;
  options.newton_krylov.cfl_max = 1000.0;
  options.newton_krylov.linear_tolerance = 0.1;
  options.line.sweeps = 2;
  options.line.refresh_interval = method == 1 ? 1 : 10;
  options.line.max_relative_change = 0.2;
  s->relaxation = time::MakePseudoTimeSolver(options, *s->residual);
  return s;
}

// Resident memory of the process in bytes (Linux /proc).
double ResidentBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) * 1024;
  }
  return 0.0;
}

void BM_InnerIteration(benchmark::State& state) {
  const double before = ResidentBytes();
  auto solver =
      MakeSolver(int(state.range(0)), int(state.range(2)), int(state.range(3)));
  const double after = ResidentBytes();
  omp_set_num_threads(int(state.range(1)));
  const int64_t cells = solver->block->CellCount();
  // DYNDERIV_BENCH_SMOKE (CI's smoke run, one iteration a row): the start
  // is left out there; on the 131k-cell grid it is minutes of LU-SGS.
  const bool smoke = std::getenv("DYNDERIV_BENCH_SMOKE") != nullptr;
  if (state.range(2) == 3 && !smoke) {
    // Past the steady start's LU-SGS iterations (newton_krylov_solver.h),
    // the only ones with no Krylov vectors: the rows time Newton's.
    for (int it = 0; it < 200; ++it) {
      auto report = solver->relaxation->Iterate(solver->u, 5.0, nullptr);
      if (!report.ok() || report->linear_iterations > 0) break;
    }
  }
  double krylov = 0.0;
  for (auto _ : state) {
    auto report = solver->relaxation->Iterate(solver->u, 5.0, nullptr);
    if (report.ok()) krylov += report->linear_iterations;
    benchmark::DoNotOptimize(report);
  }
  state.counters["krylov_per_iteration"] =
      krylov / double(std::max<int64_t>(1, state.iterations()));
  state.counters["cells"] = double(cells);
  state.counters["us_per_cell"] = benchmark::Counter(
      double(cells) * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                benchmark::Counter::kInvert);
  state.counters["bytes_per_cell"] = (after - before) / double(cells);
}
BENCHMARK(BM_InnerIteration)
    ->Args({0, 1, 0, 0})
    ->Args({0, 2, 0, 0})
    ->Args({1, 1, 0, 0})
    ->Args({1, 2, 0, 0})
    ->Args({0, 1, 1, 0})
    ->Args({0, 1, 2, 0})
    ->Args({0, 2, 2, 0})
    ->Args({1, 1, 2, 0})
    ->Args({1, 2, 2, 0})
    ->Args({2, 1, 2, 0})
    ->Args({0, 1, 3, 0})
    ->Args({0, 2, 3, 0})
    ->Args({1, 1, 3, 0})
    ->Args({1, 2, 3, 0})
    ->Args({1, 1, 2, 1})
    ->Args({1, 2, 2, 1})
    ->Args({1, 1, 3, 1})
    ->Args({1, 2, 3, 1})
    ->Args({1, 1, 2, 2})
    ->Args({1, 2, 2, 2})
    ->Args({1, 1, 3, 2})
    ->Args({1, 2, 3, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A multi-block grid's inner iteration (issue 16): the ANSR 9-caliber
// half body at 96 × 48 × 64 = 294 912 cells (CI's smoke run: 32 × 16 × 48),
// whole or cut in two along each index direction into 8 blocks of 36 864
// cells, line-implicit with the default operator refresh, Roe. Arguments:
// blocks (1 or 8), threads, and whether the threads may go over the blocks
// (MultiBlockSolver::set_threads_over_blocks; else within each).
// exchange_fraction is the time of one interface exchange (the ghost copies
// alone) over one iteration; compare the rows' times for the whole overhead of
// the blocks (the exchange, the copies of the state into the blocks' parts and
// back, shorter lines).
void BM_MultiBlockIteration(benchmark::State& state) {
  const bool smoke = std::getenv("DYNDERIV_BENCH_SMOKE") != nullptr;
  v1::CaseSpec spec =
      smoke ? AnsrNineCalibers(32, 16, 48) : AnsrNineCalibers(96, 48, 64);
  spec.mutable_numerics()->set_scheme("roe");
  const spec::FlowSetup setup = *test::ResolvedFlow(spec);
  grid::StructuredGrid grid = setup.grid.grid;
  if (state.range(0) == 8) {
    const auto half = [&](int b, int d) {
      const grid::StructuredBlock& block = grid.blocks[b];
      const int n[3] = {block.ni(), block.nj(), block.nk()};
      grid = *grid::SplitBlock(grid, b, d, n[d] / 2);
    };
    half(0, 0);
    for (int b = 0; b < 2; ++b) half(b, 1);
    for (int b = 0; b < 4; ++b) half(b, 2);
  }
  omp_set_num_threads(int(state.range(1)));
  const flow::Primitive inf =
      flow::FreestreamState(2.5, setup.gas.gamma, 0.0, 0.0);
  flow::MultiBlockFlow flow(grid, setup.moment_centre, setup.gas, setup.scheme,
                            inf);
  time::InnerSolverOptions options;
  options.line = {2, 10, 0.2, false};
  auto solver = time::MakePseudoTimeSolver(options, flow);
  if (auto* blocks = dynamic_cast<time::MultiBlockSolver*>(solver.get())) {
    blocks->set_threads_over_blocks(state.range(2) != 0);
  }
  std::vector<double> u = flow.UniformState(setup.gas.ToConservative(inf));
  for (int it = 0; it < (smoke ? 1 : 20); ++it) {
    (void)solver->Iterate(u, 5.0, nullptr);
  }
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    auto report = solver->Iterate(u, 5.0, nullptr);
    benchmark::DoNotOptimize(report);
  }
  const double iteration =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count() /
      double(std::max<int64_t>(1, state.iterations()));
  std::vector<std::vector<double>> parts(flow.size());
  for (int b = 0; b < flow.size(); ++b) flow.Unpack(u, b, parts[b]);
  const int exchanges = smoke ? 1 : 50;
  const auto exchange_start = std::chrono::steady_clock::now();
  for (int n = 0; n < exchanges; ++n) flow.Exchange(parts);
  const double exchange = std::chrono::duration<double>(
                              std::chrono::steady_clock::now() - exchange_start)
                              .count() /
                          exchanges;
  state.counters["cells"] = double(flow.CellCount());
  state.counters["ghost_copies"] = double(flow.exchange().size());
  state.counters["exchange_fraction"] = exchange / iteration;
  state.counters["us_per_cell"] =
      benchmark::Counter(double(flow.CellCount()) * 1e-6,
                         benchmark::Counter::kIsIterationInvariantRate |
                             benchmark::Counter::kInvert);
}
BENCHMARK(BM_MultiBlockIteration)
    ->Args({1, 1, 0})
    ->Args({8, 1, 0})
    ->Args({1, 2, 0})
    ->Args({8, 2, 0})
    ->Args({8, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace dynderiv

BENCHMARK_MAIN();
