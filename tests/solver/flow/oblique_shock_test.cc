// Verification: the attached oblique shock of a 2-D compression ramp, against
// the exact θ-β-M and Rankine–Hugoniot relations, for both schemes.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/lu_sgs.h"
#include "solver/time/pseudo_time.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

constexpr double kGamma = 1.4;

// Weak-shock angle from tan δ = 2 cot β (M² sin²β − 1)/(M²(γ + cos 2β) + 2),
// by bisection between the Mach angle and the angle of maximum deflection.
double ShockAngle(double mach, double delta) {
  auto deflection = [&](double beta) {
    const double s = std::sin(beta);
    return std::atan(2.0 / std::tan(beta) * (mach * mach * s * s - 1.0) /
                     (mach * mach * (kGamma + std::cos(2 * beta)) + 2.0));
  };
  double lo = std::asin(1.0 / mach), hi = lo;
  // The deflection rises from 0 at the Mach angle to its maximum.
  double best = 0.0;
  for (double b = lo; b < M_PI / 2; b += 1e-4) {
    if (deflection(b) > best) {
      best = deflection(b);
      hi = b;
    }
  }
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (deflection(mid) < delta ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Discretization {
  SchemeOptions::Flux flux;
  SchemeOptions::Limiter limiter;
  // Van Albada's limiter buzzes at this shock: the residual stalls about
  // two orders down while the solution is already accurate (minmod
  // converges to round-off), so only the minmod runs must converge.
  bool must_converge;
};

class ObliqueShockTest : public ::testing::TestWithParam<Discretization> {};

TEST_P(ObliqueShockTest, ShockAngleAndPressureRatio) {
  const double mach = 2.0, ramp = 10.0, delta = ramp * M_PI / 180.0;
  const grid::StructuredGrid grid = testing::Ramp(80, 64, ramp);
  FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const IdealGas gas{kGamma};
  SchemeOptions scheme;
  scheme.entropy_fix = 0.1;  // Harten's δ for Roe (the case default)
  scheme.flux = GetParam().flux;
  scheme.limiter = GetParam().limiter;
  const Primitive inf = FreestreamState(mach, kGamma, 0.0, 0.0);
  ResidualEvaluator residual(block, gas, scheme, inf);
  time::LuSgsSolver lusgs(residual);
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  const Conservative q = gas.ToConservative(inf);
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  time::PseudoTimeControls controls;
  controls.cfl = 10.0;
  controls.cfl_start = 1.0;
  controls.cfl_ramp_iterations = 50;
  controls.max_iterations = 1500;
  controls.residual_drop = 8.0;
  auto report = time::IterateToConvergence(lusgs, u, controls, nullptr);
  ASSERT_TRUE(report.ok()) << report.status();
  if (GetParam().must_converge) {
    EXPECT_TRUE(report->converged) << report->orders_dropped;
  }
  std::vector<double> r(u.size());
  residual.Evaluate(u, r);  // wall pressures and primitives of the final state

  const double beta = ShockAngle(mach, delta);
  const double ms = mach * std::sin(beta);
  const double ratio = 1.0 + 2.0 * kGamma / (kGamma + 1.0) * (ms * ms - 1.0);
  const double p1 = inf[4], p2 = ratio * p1;
  // Wall pressure on the ramp away from the corner and the outflow.
  double worst_wall = 0.0;
  for (const auto& wall : residual.wall_faces()) {
    const double x = block.Faces(wall.d).centre0[wall.face].x();
    if (x < 0.3 || x > 1.3) continue;
    worst_wall = std::max(worst_wall, std::abs(wall.pressure / p2 - 1.0));
  }
  EXPECT_LT(worst_wall, 5e-3);
  // Shock position on each column: where p crosses (p1 + p2)/2.
  const std::vector<double>& w = residual.primitive();
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < block.ci(); ++i) {
    const double x = block.CentreReference(i, 0, 0).x();
    if (x < 0.5 || x > 1.3) continue;
    for (int k = block.ck() - 2; k >= 0; --k) {
      const double pa = w[kVars * block.Cell(i, 0, k) + 4];
      const double pb = w[kVars * block.Cell(i, 0, k + 1) + 4];
      const double mid = 0.5 * (p1 + p2);
      if (pa >= mid && pb < mid) {
        const double ya = block.CentreReference(i, 0, k).y();
        const double yb = block.CentreReference(i, 0, k + 1).y();
        const double y = ya + (yb - ya) * (pa - mid) / (pa - pb);
        sum += std::atan2(y, x);
        ++count;
        break;
      }
    }
  }
  ASSERT_GT(count, 10);
  EXPECT_NEAR(sum / count / beta, 1.0, 5e-3)
      << "beta " << sum / count * 180 / M_PI << " vs " << beta * 180 / M_PI;
}

INSTANTIATE_TEST_SUITE_P(
    Schemes, ObliqueShockTest,
    ::testing::Values(Discretization{SchemeOptions::Flux::kStegerWarming,
                                     SchemeOptions::Limiter::kMinmod, true},
                      Discretization{SchemeOptions::Flux::kRoe,
                                     SchemeOptions::Limiter::kMinmod, true},
                      Discretization{SchemeOptions::Flux::kRoe,
                                     SchemeOptions::Limiter::kVanAlbada,
                                     false}));

}  // namespace
}  // namespace dynderiv::flow
