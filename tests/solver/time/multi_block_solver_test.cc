// The block-Jacobi iteration of a split grid converges to the single
// block's solution: a supersonic compression ramp split into four blocks
// (two of them reoriented) gives the single block's wall loads to the
// convergence tolerance, with each inner solver; the iterations it needs
// beside the single block's are printed (the cost of lagging the
// interfaces).
#include "solver/time/multi_block_solver.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "solver/flow/multi_block_flow.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/block_split.h"
#include "solver/loads/force_integrator.h"
#include "solver/time/pseudo_time.h"
#include "solver/time/solver_registry.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::time {
namespace {

// The case defaults (spec/case_defaults.cc, spec/flow_setup.cc).
InnerSolverOptions CaseDefaults(InnerSolverOptions::Method method) {
  InnerSolverOptions options;
  options.method = method;
  options.line = {2, 10, 0.2, false};
  options.newton_krylov.krylov_dimension = 10;
  options.newton_krylov.cfl_growth = 1.0;
  options.newton_krylov.cfl_max = 1000.0;
  options.newton_krylov.linear_tolerance = 0.1;
  options.newton_krylov.newton_switch = 0.9;
  return options;
}

struct Solution {
  loads::Coefficients loads;
  ConvergenceReport report;
};

// The ramp's Mach 2 flow with Roe's flux, and its uniform start.
struct RampFlow {
  explicit RampFlow(const grid::StructuredGrid& grid)
      : inf(flow::FreestreamState(2.0, gas.gamma, 0.0, 0.0)),
        flow(grid, Eigen::Vector3d::Zero(), gas, Scheme(), inf) {}
  static flow::SchemeOptions Scheme() {
    flow::SchemeOptions scheme;
    scheme.flux = flow::SchemeOptions::Flux::kRoe;
    scheme.entropy_fix = 0.1;
    return scheme;
  }
  std::vector<double> Start() const {
    return flow.UniformState(gas.ToConservative(inf));
  }
  const flow::IdealGas gas;
  const flow::Primitive inf;
  flow::MultiBlockFlow flow;
};

Solution Solve(const grid::StructuredGrid& grid,
               InnerSolverOptions::Method method, bool viscous = false) {
  RampFlow ramp(grid);
  const flow::IdealGas& gas = ramp.gas;
  flow::MultiBlockFlow& flow = ramp.flow;
  if (viscous) {
    flow::ViscousModel model;
    model.reynolds = 2000.0;
    model.theta_inf = 1.0 / gas.gamma;
    for (int b = 0; b < flow.size(); ++b) flow.residual(b).SetViscous(model);
  }
  auto solver = MakePseudoTimeSolver(CaseDefaults(method), flow);
  std::vector<double> u = ramp.Start();
  PseudoTimeControls controls;
  controls.cfl = method == InnerSolverOptions::Method::kLuSgs ? 5.0 : 20.0;
  controls.cfl_start = 1.0;
  controls.cfl_ramp_iterations = 30;
  controls.max_iterations = 3000;
  controls.residual_drop = 10.0;
  auto report = IterateToConvergence(*solver, u, controls, nullptr);
  EXPECT_TRUE(report.ok()) << report.status();
  Solution s;
  if (!report.ok()) return s;
  s.report = *report;
  std::vector<double> r;
  flow.Evaluate(u, r);
  s.loads = loads::IntegrateLoads(flow, loads::ReferenceValues(), 0.0, 0.0);
  return s;
}

grid::StructuredGrid SplitRamp(const grid::StructuredGrid& single) {
  grid::StructuredGrid g =
      *grid::SplitBlock(single, 0, 0, 13);  // past the corner
  g = *grid::SplitBlock(g, 0, 2, 6);
  g = *grid::SplitBlock(g, 1, 2, 9);
  g = *grid::ReindexBlock(g, 1, {-1, 2, -3});
  g = *grid::ReindexBlock(g, 3, {3, -2, 1});
  for (grid::BlockInterface& c : g.interfaces) {
    EXPECT_TRUE(grid::CheckInterface(g, "interface", c).ok());
  }
  return g;
}

class MultiBlockSolverTest
    : public ::testing::TestWithParam<InnerSolverOptions::Method> {};

TEST_P(MultiBlockSolverTest, SplitRampConvergesToTheSingleBlockLoads) {
  const grid::StructuredGrid single = flow::testing::Ramp(32, 16, 10.0);
  const grid::StructuredGrid split = SplitRamp(single);
  ASSERT_EQ(split.blocks.size(), 4u);
  const Solution one = Solve(single, GetParam());
  const Solution four = Solve(split, GetParam());
  ASSERT_TRUE(one.report.converged) << one.report.orders_dropped;
  ASSERT_TRUE(four.report.converged) << four.report.orders_dropped;
  std::printf("ramp, %d cells: %d iterations on one block, %d on four\n",
              int(single.CellCount()), one.report.iterations,
              four.report.iterations);
  // The ramp's wall normal is y (its span z is the one-cell j direction).
  EXPECT_NEAR(four.loads.CY, one.loads.CY, 1e-9 * std::abs(one.loads.CY));
  EXPECT_NEAR(four.loads.CA, one.loads.CA, 1e-9 * std::abs(one.loads.CA));
  EXPECT_NEAR(four.loads.Cn, one.loads.Cn, 1e-9 * std::abs(one.loads.Cn));
  // The ramp is loaded: a wrong interface would not cancel out.
  EXPECT_GT(std::abs(one.loads.CY), 0.02);
}

TEST_P(MultiBlockSolverTest, ViscousSplitRampConverges) {
  const grid::StructuredGrid single = flow::testing::Ramp(32, 16, 10.0);
  const grid::StructuredGrid split = SplitRamp(single);
  const Solution one = Solve(single, GetParam(), true);
  const Solution four = Solve(split, GetParam(), true);
  std::printf(
      "viscous ramp: one block %d iterations %.2f orders; four %d "
      "iterations %.2f orders\n",
      one.report.iterations, one.report.orders_dropped, four.report.iterations,
      four.report.orders_dropped);
  ASSERT_TRUE(one.report.converged);
  EXPECT_TRUE(four.report.converged);
  EXPECT_NEAR(four.loads.CY, one.loads.CY, 1e-8 * std::abs(one.loads.CY));
}

TEST(ThreadsOverBlocksTest, WholeBlocksWhereTheyShareOutEvenly) {
  EXPECT_TRUE(ThreadsOverBlocks(std::vector<int64_t>(8, 1000), 2));
  EXPECT_TRUE(ThreadsOverBlocks({4, 3, 3, 2}, 2));  // 4 + 2 against 3 + 3
  EXPECT_FALSE(ThreadsOverBlocks({90, 10}, 2));
  EXPECT_FALSE(ThreadsOverBlocks({1, 1, 1}, 2));  // 2 of 3 on one thread
  EXPECT_FALSE(ThreadsOverBlocks({5, 5}, 1));
  EXPECT_FALSE(ThreadsOverBlocks({5}, 4));
}

// Threads over the blocks give the bits of one thread: four equal blocks
// on two threads, each inner solver, 40 iterations from the freestream.
TEST_P(MultiBlockSolverTest, ThreadsOverBlocksGiveTheBitsOfOneThread) {
  const grid::StructuredGrid single = flow::testing::Ramp(32, 16, 10.0);
  grid::StructuredGrid split = *grid::SplitBlock(single, 0, 0, 16);
  split = *grid::SplitBlock(split, 0, 2, 5);
  split = *grid::SplitBlock(split, 1, 2, 5);
  ASSERT_EQ(split.blocks.size(), 4u);
  std::vector<int64_t> cells;
  for (const auto& b : split.blocks) cells.push_back(b.CellCount());
  ASSERT_TRUE(ThreadsOverBlocks(cells, 2));
  auto run = [&](int threads) {
    RampFlow ramp(split);
    auto solver = MakePseudoTimeSolver(CaseDefaults(GetParam()), ramp.flow);
    const std::vector<double> start = ramp.Start();
    std::vector<double> u = start;
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    for (int n = 0; n < 40; ++n) {
      auto report = solver->Iterate(u, 5.0, nullptr);
      EXPECT_TRUE(report.ok()) << report.status();
      if (!report.ok()) break;
    }
    omp_set_num_threads(before);
    // The iterations moved the flow: the comparison is not of freestreams.
    EXPECT_NE(u, start);
    return u;
  };
  const std::vector<double> one = run(1);
  const std::vector<double> two = run(2);
  ASSERT_EQ(one.size(), two.size());
  size_t differ = 0;
  for (size_t i = 0; i < one.size(); ++i) differ += one[i] != two[i];
  EXPECT_EQ(differ, 0u);
}

// A block's solver that reports a fixed residual and records its goals.
class FixedResidualSolver : public PseudoTimeSolver {
 public:
  FixedResidualSolver(int64_t stored, double residual, double* goal)
      : r_(size_t(stored), 0.0), residual_(residual), goal_(goal) {}
  absl::StatusOr<IterationReport> Iterate(std::vector<double>&, double,
                                          const PhysicalTimeTerms*) override {
    IterationReport report;
    report.residual = residual_;
    return report;
  }
  absl::StatusOr<double> ResidualNorm(std::vector<double>&,
                                      const PhysicalTimeTerms*) override {
    return residual_;
  }
  const std::vector<double>& residual() const override { return r_; }
  void SetGoal(double target, int) override { *goal_ = target; }

 private:
  std::vector<double> r_;
  double residual_;
  double* goal_;
};

TEST(MultiBlockGoalTest, EachBlockIsAskedForItsShareOfTheGoal) {
  // Four blocks of the split ramp with residuals 1, 2, 4 and 8 (times
  // 1e-3): the total is their cell-weighted RMS; a block below it is asked
  // for the goal times its residual over the total, a block above it for
  // the goal. Before any iteration every block gets the goal.
  RampFlow ramp(SplitRamp(flow::testing::Ramp(32, 16, 10.0)));
  std::vector<double> goals(4, 0.0);
  std::vector<std::unique_ptr<PseudoTimeSolver>> solvers;
  for (int b = 0; b < 4; ++b) {
    solvers.push_back(std::make_unique<FixedResidualSolver>(
        ramp.flow.block(b).CellCount() * flow::kVars, 1e-3 * (1 << b),
        &goals[b]));
  }
  MultiBlockSolver solver(ramp.flow, std::move(solvers));
  solver.SetGoal(1e-6, 10);
  for (double g : goals) EXPECT_EQ(g, 1e-6);
  std::vector<double> u = ramp.Start();
  auto report = solver.Iterate(u, 10.0, nullptr);
  ASSERT_TRUE(report.ok()) << report.status();
  const double total = report->residual;
  solver.SetGoal(1e-6, 9);
  int below = 0;
  for (int b = 0; b < 4; ++b) {
    const double r = 1e-3 * (1 << b);
    if (r < total) {
      ++below;
      EXPECT_DOUBLE_EQ(goals[b], 1e-6 * r / total) << "block " << b;
    } else {
      EXPECT_EQ(goals[b], 1e-6) << "block " << b;
    }
  }
  EXPECT_GE(below, 1);
  EXPECT_LE(below, 3);
}

INSTANTIATE_TEST_SUITE_P(
    Solvers, MultiBlockSolverTest,
    ::testing::Values(InnerSolverOptions::Method::kLineImplicit,
                      InnerSolverOptions::Method::kLuSgs,
                      InnerSolverOptions::Method::kNewtonKrylov),
    [](const auto& info) {
      switch (info.param) {
        case InnerSolverOptions::Method::kLuSgs:
          return std::string("LuSgs");
        case InnerSolverOptions::Method::kNewtonKrylov:
          return std::string("NewtonKrylov");
        default:
          return std::string("LineImplicit");
      }
    });

}  // namespace
}  // namespace dynderiv::time
