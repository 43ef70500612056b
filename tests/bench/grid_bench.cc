// Grid generation, metrics and I/O throughput. Read the numbers; tests never
// assert them. The 0.3-million-cell case is the ANSR 9-caliber grid of
// cases/ansr/ansr_9cal_cg5.32_pitch.json refined to 96 x 64 x 48; the
// 1-million-cell one the same at 192 x 128 x 48 (1 179 648 cells).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "solver/geometry/analytic_bodies.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/block_split.h"
#include "solver/grid/body_of_revolution_grid.h"
#include "solver/grid/cgns_file.h"
#include "solver/grid/finned_body_grid.h"
#include "solver/grid/grid_quality.h"
#include "solver/grid/plot3d.h"

namespace dynderiv {
namespace {

// axial x (2/3 axial) x 48 cells: 96 gives 294 912.
grid::BodyGridOptions AnsrOptions(int axial) {
  grid::BodyGridOptions o;
  o.axial = axial;
  o.circumferential = 2 * axial / 3;
  o.normal = 48;
  o.half_body = true;
  o.wall_spacing = 2e-3;
  o.growth_limit = 1.15;
  o.mach = 2.5;
  o.gamma = 1.4;
  return o;
}

std::unique_ptr<geometry::BodyOfRevolution> Ansr() {
  return *geometry::MakeOgiveCylinder({.diameter = 1.0,
                                       .nose_length_calibers = 3.0,
                                       .total_length_calibers = 9.0});
}

void BM_GenerateBodyGrid(benchmark::State& state) {
  const auto body = Ansr();
  const grid::BodyGridOptions o = AnsrOptions(int(state.range(0)));
  int64_t cells = 0;
  for (auto _ : state) {
    auto g = grid::GenerateBodyOfRevolutionGrid(*body, o);
    cells = g->CellCount();
    benchmark::DoNotOptimize(g);
  }
  state.counters["cells"] = double(cells);
  state.SetItemsProcessed(state.iterations() * cells);
}
BENCHMARK(BM_GenerateBodyGrid)
    ->Arg(48)
    ->Arg(96)
    ->Arg(192)
    ->Unit(benchmark::kMillisecond);

// The Basic Finner's three levels of docs/basic_finner_study.py (a half
// body with four "+" fins; level 0, 1, 2: 30 720, 103 680, 349 920 cells).
void BM_GenerateBasicFinnerGrid(benchmark::State& state) {
  const auto body =
      *geometry::MakeConeCylinder({.diameter = 1.0,
                                   .nose_length_calibers = 2.84,
                                   .total_length_calibers = 10.0});
  const double scale = std::pow(1.5, double(state.range(0)));
  grid::BodyGridOptions o;
  o.axial = int(std::lround(48 * scale));
  o.circumferential = int(std::lround(16 * scale));
  o.normal = int(std::lround(40 * scale));
  o.half_body = true;
  o.wall_spacing = 0.004 / scale;
  o.growth_limit = 1.2;
  o.mach = 2.375;
  o.gamma = 1.4;
  const geometry::FinSet fins{
      .count = 4, .chord = 1.0, .span = 1.0, .trailing_edge_x = 10.0};
  int64_t cells = 0;
  for (auto _ : state) {
    auto g = grid::GenerateFinnedBodyGrid(*body, fins, o);
    if (!g.ok()) {
      state.SkipWithError(std::string(g.status().message()).c_str());
      return;
    }
    cells = g->CellCount();
    benchmark::DoNotOptimize(g);
  }
  state.counters["cells"] = double(cells);
  state.SetItemsProcessed(state.iterations() * cells);
}
BENCHMARK(BM_GenerateBasicFinnerGrid)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

void BM_GenerateSmoothedBodyGrid(benchmark::State& state) {
  const auto body = Ansr();
  grid::BodyGridOptions o = AnsrOptions(96);
  o.smoothing_iterations = int(state.range(0));
  for (auto _ : state) {
    auto g = grid::GenerateBodyOfRevolutionGrid(*body, o);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_GenerateSmoothedBodyGrid)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Metrics(benchmark::State& state) {
  const auto g = *grid::GenerateBodyOfRevolutionGrid(*Ansr(), AnsrOptions(96));
  for (auto _ : state) {
    auto m = grid::ComputeMetrics(g.blocks[0]);
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * g.CellCount());
}
BENCHMARK(BM_Metrics)->Unit(benchmark::kMillisecond);

void BM_QualityReport(benchmark::State& state) {
  const auto g = *grid::GenerateBodyOfRevolutionGrid(*Ansr(), AnsrOptions(96));
  const std::vector<grid::BlockMetrics> m = {grid::ComputeMetrics(g.blocks[0])};
  for (auto _ : state) {
    auto q = grid::AssessQuality(g, m);
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_QualityReport)->Unit(benchmark::kMillisecond);

void BM_Plot3dBinaryRoundTrip(benchmark::State& state) {
  const auto g = *grid::GenerateBodyOfRevolutionGrid(*Ansr(), AnsrOptions(96));
  const std::string path =
      (std::filesystem::temp_directory_path() / "dynderiv_bench_grid.xyz")
          .string();
  for (auto _ : state) {
    auto s = grid::WritePlot3d(g.blocks, path, grid::Plot3dFormat::kBinary);
    auto back = grid::ReadPlot3d(path, 1 << 26);
    benchmark::DoNotOptimize(back);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Plot3dBinaryRoundTrip)->Unit(benchmark::kMillisecond);

// Reading a CGNS file of the ANSR grid at 96 (0.3 M cells) or 192
// (1.2 M cells) axial cells, cut into 8 blocks (with its conditions and
// interfaces, checked node by node on reading).
void BM_ReadCgns(benchmark::State& state) {
  grid::StructuredGrid g = *grid::GenerateBodyOfRevolutionGrid(
      *Ansr(), AnsrOptions(int(state.range(0))));
  const auto half = [&](int b, int d) {
    const grid::StructuredBlock& block = g.blocks[b];
    const int n[3] = {block.ni(), block.nj(), block.nk()};
    g = *grid::SplitBlock(g, b, d, n[d] / 2);
  };
  half(0, 0);
  for (int b = 0; b < 2; ++b) half(b, 1);
  for (int b = 0; b < 4; ++b) half(b, 2);
  const std::string path =
      (std::filesystem::temp_directory_path() / "dynderiv_bench_grid.cgns")
          .string();
  if (!grid::WriteCgnsGrid(g, nullptr, path).ok()) {
    state.SkipWithError("writing the CGNS file failed");
    return;
  }
  for (auto _ : state) {
    auto back = grid::ReadCgnsGrid(path, 1 << 26);
    if (!back.ok()) state.SkipWithError("reading the CGNS file failed");
    benchmark::DoNotOptimize(back);
  }
  state.counters["cells"] = double(g.CellCount());
  state.counters["bytes"] = double(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadCgns)->Arg(96)->Arg(192)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dynderiv

BENCHMARK_MAIN();
