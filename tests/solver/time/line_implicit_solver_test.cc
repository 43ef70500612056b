// The line-implicit relaxation solves the first-order implicit system: with
// enough sweeps its update is the direct solution of the assembled system,
// whatever the line direction and the colouring; the result does not depend
// on the number of threads.
#include "solver/time/line_implicit_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>

#include "solver/flow/implicit_operator.h"
#include "solver/time/time_terms.h"
#include "tests/solver/time/time_test_problem.h"

namespace dynderiv::time {
namespace {

using flow::kVars;
using grid::BlockFace;
using testing::Patches;
using testing::Problem;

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
    // The factored line blocks are held in single precision: the sweeps
    // converge to the solve of the system with its line blocks rounded to
    // 6e-8 (they reached 1e-10 in double).
    EXPECT_LT(many, 1e-6) << "wall " << grid::BlockFaceName(wall);
    EXPECT_GT(few, 1e-4) << few;  // one sweep is not a direct solve
    EXPECT_LT(few, 0.5);
  }
}

TEST(LineImplicitSolverTest, SameBitsForAnyNumberOfThreads) {
#ifdef _OPENMP
  const auto states = testing::StatesByThreadCount(
      [](flow::ResidualEvaluator& r) {
        return std::make_unique<LineImplicitSolver>(
            r, LineRelaxationOptions{2, 2, 0.2});
      },
      50.0);
  EXPECT_EQ(states[0], states[1]);
  EXPECT_EQ(states[0], states[2]);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
}  // namespace dynderiv::time
