#include "solver/time/time_terms.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/solver/time/time_test_problem.h"

namespace dynderiv::time {
namespace {

using flow::kVars;
using testing::Patches;
using testing::Problem;

// Every cell of the test problem gets the same update; returns the updated
// first interior cell and the count of limited cells.
int64_t UpdateEveryCell(Problem& p, const double (&q)[kVars],
                        const double (&dq)[kVars], double out[kVars]) {
  std::vector<double> du(p.u.size(), 0.0);
  for (int64_t c = 0; c < p.block.StoredCells(); ++c) {
    for (int v = 0; v < kVars; ++v) {
      p.u[kVars * c + v] = q[v];
      du[kVars * c + v] = dq[v];
    }
  }
  const int64_t limited = ApplyLimitedUpdate(p.block, p.gas, du, 0.2, p.u);
  const int64_t c = p.block.Cell(0, 0, 0);
  for (int v = 0; v < kVars; ++v) out[v] = p.u[kVars * c + v];
  return limited;
}

// The update of the blunt cone's nose cell at CFL 20 that emptied it: the
// full step takes the density to −1.9, where the pressure formula returns a
// positive number that says nothing about the segment before it. Scaled by
// that number the pressure went to −0.034.
TEST(ApplyLimitedUpdateTest, AnUpdateThatEmptiesTheCellKeepsItsPressure) {
  Problem p(Patches(grid::BlockFace::kKMin));
  const double q[kVars] = {1.0374098550288131, 1.056227924378712,
                           -0.00040409544217554709, -0.0028519584748736091,
                           0.64165475043691511};
  const double dq[kVars] = {-2.9107028885413477, -0.048095636045145884,
                            -0.13706798894885919, -0.049220303857900077,
                            -0.8153997822691782};
  double out[kVars];
  EXPECT_EQ(UpdateEveryCell(p, q, dq, out), p.block.CellCount());
  const double p0 = p.gas.Pressure(q), p1 = p.gas.Pressure(out);
  EXPECT_GE(p1, 0.8 * p0 * (1.0 - 1e-12));
  EXPECT_LE(p1, 1.2 * p0 * (1.0 + 1e-12));
  EXPECT_GE(out[0], 0.8 * q[0] * (1.0 - 1e-12));
  // Along the step: the update is a fraction of the full one.
  const double alpha = (out[0] - q[0]) / dq[0];
  EXPECT_GT(alpha, 0.0);
  for (int v = 1; v < kVars; ++v) {
    EXPECT_NEAR(out[v], q[v] + alpha * dq[v], 1e-14);
  }
}

// An update that keeps the cell's density positive is scaled by the larger
// of its density and pressure changes, as it always was; one within the
// limit is taken whole. At rest the pressure is linear along the step, so
// the limit is reached exactly.
TEST(ApplyLimitedUpdateTest, ScalesByTheLargerRelativeChange) {
  Problem p(Patches(grid::BlockFace::kKMin));
  const double q[kVars] = {1.0, 0.0, 0.0, 0.0, 2.0};
  double out[kVars];
  const double small[kVars] = {0.01, 0.0, 0.0, 0.0, 0.02};
  EXPECT_EQ(UpdateEveryCell(p, q, small, out), 0);
  EXPECT_DOUBLE_EQ(out[4], 2.02);
  const double large[kVars] = {-0.1, 0.0, 0.0, 0.0, -1.5};
  EXPECT_EQ(UpdateEveryCell(p, q, large, out), p.block.CellCount());
  const double p0 = p.gas.Pressure(q);
  EXPECT_NEAR(p.gas.Pressure(out), 0.8 * p0, 1e-12);
}

}  // namespace
}  // namespace dynderiv::time
