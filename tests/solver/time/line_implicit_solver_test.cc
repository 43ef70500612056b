// The line-implicit relaxation solves the first-order implicit system: with
// enough sweeps its update is the direct solution of the assembled system,
// whatever the line direction and the colouring; the result does not depend
// on the number of threads.
#include "solver/time/line_implicit_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "solver/flow/implicit_operator.h"
#include "solver/time/time_terms.h"
#include "tests/solver/flow/flow_test_grids.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::time {
namespace {

using flow::kVars;
using grid::BlockFace;
using grid::BoundaryKind;
using grid::BoundaryPatch;

struct Problem {
  explicit Problem(const std::vector<BoundaryPatch>& patches)
      : block(flow::testing::DistortedBox(6, 5, 4), patches,
              Eigen::Vector3d(0.6, 0.5, 0.4)),
        residual(block, gas, Scheme(),
                 flow::FreestreamState(0.7, 1.4, 0.1, 0.05)) {
    flow::RigidPose pose;
    pose.velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
    pose.angular_velocity = Eigen::Vector3d(0.2, 0.4, -0.1);
    block.SetPose(pose);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    u.resize(size_t(kVars * block.StoredCells()));
    const flow::Primitive state{1.1, 0.5, -0.2, 0.3, 0.8};
    for (int64_t c = 0; c < block.StoredCells(); ++c) {
      flow::Primitive w = state;
      for (int m = 0; m < kVars; ++m) w[m] *= 1.0 + 1e-3 * unit(random);
      const flow::Conservative q = gas.ToConservative(w);
      for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
    }
  }
  static flow::SchemeOptions Scheme() {
    flow::SchemeOptions s;
    s.flux = flow::SchemeOptions::Flux::kRoe;
    s.limiter = flow::SchemeOptions::Limiter::kVanAlbada;
    s.entropy_fix = 0.1;
    return s;
  }
  // Row of interior cell (i, j, k), component m, in the dense system.
  int Row(int i, int j, int k, int m) const {
    return kVars * (i + block.ci() * (j + block.cj() * k)) + m;
  }

  flow::IdealGas gas{1.4};
  flow::FlowBlock block;
  flow::ResidualEvaluator residual;
  std::vector<double> u;
};

std::vector<BoundaryPatch> Patches(BlockFace wall) {
  std::vector<BoundaryPatch> p = {
      {0, BlockFace::kIMin, BoundaryKind::kSupersonicOutflow},
      {0, BlockFace::kIMax, BoundaryKind::kFarField},
      {0, BlockFace::kJMin, BoundaryKind::kPeriodic},
      {0, BlockFace::kJMax, BoundaryKind::kPeriodic},
      {0, BlockFace::kKMin, BoundaryKind::kSymmetry},
      {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  for (BoundaryPatch& patch : p) {
    if (patch.face == wall) patch.kind = BoundaryKind::kWall;
  }
  return p;
}

// max |ΔU − ΔU_direct| / max |ΔU_direct| after one iteration.
double DistanceToDirectSolve(BlockFace wall, int sweeps, double cfl,
                             int* line_direction, int* colours) {
  Problem a(Patches(wall));
  // The direct solution, from the same linearization.
  std::vector<double> r(a.u.size());
  std::vector<double> u0 = a.u;
  a.residual.Evaluate(u0, r);
  flow::ImplicitOperator op(a.residual);
  op.Linearize(u0);
  const flow::FlowBlock& b = a.block;
  const int n = kVars * int(b.CellCount());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs(n);
  std::vector<double> e(a.u.size(), 0.0), column(a.u.size(), 0.0);
  for (int k = 0; k < b.ck(); ++k) {
    for (int j = 0; j < b.cj(); ++j) {
      for (int i = 0; i < b.ci(); ++i) {
        const double diagonal = SpectralRadiusSum(a.residual, i, j, k) / cfl;
        for (int v = 0; v < kVars; ++v) {
          const int col = a.Row(i, j, k, v);
          rhs(col) = -r[kVars * b.Cell(i, j, k) + v];
          e[kVars * b.Cell(i, j, k) + v] = 1.0;
          op.Apply(e, column);
          e[kVars * b.Cell(i, j, k) + v] = 0.0;
          for (int kk = 0; kk < b.ck(); ++kk) {
            for (int jj = 0; jj < b.cj(); ++jj) {
              for (int ii = 0; ii < b.ci(); ++ii) {
                for (int w = 0; w < kVars; ++w) {
                  m(a.Row(ii, jj, kk, w), col) =
                      column[kVars * b.Cell(ii, jj, kk) + w];
                }
              }
            }
          }
          m(col, col) += diagonal;
        }
      }
    }
  }
  const Eigen::VectorXd direct = m.partialPivLu().solve(rhs);

  LineImplicitSolver solver(a.residual, {sweeps, 1, 1.0});
  *line_direction = solver.line_direction();
  *colours = solver.colours();
  std::vector<double> u = u0;
  auto report = solver.Iterate(u, cfl, nullptr);
  EXPECT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->limited_cells, 0);
  double error = 0.0, scale = 0.0;
  for (int k = 0; k < b.ck(); ++k) {
    for (int j = 0; j < b.cj(); ++j) {
      for (int i = 0; i < b.ci(); ++i) {
        for (int v = 0; v < kVars; ++v) {
          const size_t s = size_t(kVars * b.Cell(i, j, k) + v);
          const double du = u[s] - u0[s];
          error = std::max(error, std::abs(du - direct(a.Row(i, j, k, v))));
          scale = std::max(scale, std::abs(direct(a.Row(i, j, k, v))));
        }
      }
    }
  }
  return error / scale;
}

TEST(LineImplicitSolverTest, ConvergesToTheDirectSolveAlongEitherDirection) {
  for (BlockFace wall : {BlockFace::kKMin, BlockFace::kIMin}) {
    int direction = -1, colours = 0;
    const double few =
        DistanceToDirectSolve(wall, 1, 10.0, &direction, &colours);
    const double many =
        DistanceToDirectSolve(wall, 60, 10.0, &direction, &colours);
    EXPECT_EQ(direction, wall == BlockFace::kKMin ? 2 : 0);
    // j is periodic over 5 cells: an odd seam needs a third colour (the
    // greedy colouring takes a fourth).
    EXPECT_GE(colours, 3);
    EXPECT_LE(colours, 4);
    EXPECT_LT(many, 1e-10) << "wall " << grid::BlockFaceName(wall);
    EXPECT_GT(few, 1e-6);  // one sweep is not a direct solve
    EXPECT_LT(few, 0.5);
  }
}

TEST(LineImplicitSolverTest, SameBitsForAnyNumberOfThreads) {
#ifdef _OPENMP
  std::vector<std::vector<double>> results;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Problem a(Patches(BlockFace::kKMin));
    LineImplicitSolver solver(a.residual, {2, 2, 0.2});
    PhysicalTimeTerms terms;
    std::vector<double> un = a.u;
    terms.dt = 0.3;
    terms.a0 = 1.0;
    terms.a1 = -1.0;
    terms.a2 = 0.0;
    terms.u_n = &un;
    for (int it = 0; it < 3; ++it) {
      ASSERT_TRUE(solver.Iterate(a.u, 50.0, &terms).ok());
    }
    results.push_back(a.u);
  }
  omp_set_num_threads(1);
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
}  // namespace dynderiv::time
