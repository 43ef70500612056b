// Loads: a half body gives the full body's coefficients (doubling and the
// symmetric components), body and wind axes agree with the rotation by α.
// Robustness: a non-physical state stops with an error naming the step,
// iteration and cell.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/run/steady_run.h"
#include "solver/spec/flow_setup.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/lu_sgs.h"
#include "tests/solver/flow/flow_test_grids.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

using ::testing::HasSubstr;

v1::CaseSpec Cone(bool half, int circumferential) {
  v1::CaseSpec spec;
  spec.mutable_geometry()->mutable_sharp_cone()->set_half_angle_deg(10.0);
  spec.mutable_geometry()->mutable_sharp_cone()->set_length(1.0);
  auto* g = spec.mutable_grid();
  g->set_axial(12);
  g->set_circumferential(circumferential);
  g->set_normal(16);
  g->set_half_body(half);
  g->set_wall_spacing(0.02);
  g->set_growth_limit(1.2);
  spec.mutable_flow()->set_mach(2.5);
  spec.mutable_flow()->set_alpha_deg(5.0);
  spec.mutable_reference()->mutable_moment_center()->set_x(0.6);
  spec.mutable_numerics()->set_cfl(10.0);
  spec.mutable_numerics()->set_steady_residual_drop(7.0);
  return spec;
}

TEST(LoadsTest, HalfBodyEqualsFullBodyAndWindAxesRotateByAlpha) {
  auto half = test::ResolvedFlow(Cone(true, 8));
  auto full = test::ResolvedFlow(Cone(false, 16));
  ASSERT_TRUE(half.ok() && full.ok());
  auto h = run::RunSteady(*half);
  auto f = run::RunSteady(*full);
  ASSERT_TRUE(h.ok() && f.ok()) << h.status() << f.status();
  const loads::Coefficients &a = h->coefficients, &b = f->coefficients;
  // The same 16 facets around: the same loads to convergence level.
  EXPECT_NEAR(a.CN, b.CN, 1e-5 * std::abs(b.CN));
  EXPECT_NEAR(a.CA, b.CA, 1e-5 * std::abs(b.CA));
  EXPECT_NEAR(a.Cm, b.Cm, 1e-5 * std::abs(b.Cm));
  EXPECT_EQ(a.CY, 0.0);
  EXPECT_EQ(a.Cl, 0.0);
  EXPECT_EQ(a.Cn, 0.0);
  EXPECT_NEAR(b.CY, 0.0, 1e-7);
  EXPECT_NEAR(b.Cn, 0.0, 1e-7);
  EXPECT_GT(a.CN, 0.0);
  const double alpha = 5.0 * M_PI / 180.0;
  EXPECT_NEAR(a.CL, a.CN * std::cos(alpha) - a.CA * std::sin(alpha), 1e-12);
  EXPECT_NEAR(a.CD, a.CN * std::sin(alpha) + a.CA * std::cos(alpha), 1e-12);
  // Moving the moment centre by Δx changes Cm by CN·Δx/Lref (Lref is the
  // base diameter here).
  v1::CaseSpec moved = Cone(true, 8);
  moved.mutable_reference()->mutable_moment_center()->set_x(0.2);
  auto m = run::RunSteady(*test::ResolvedFlow(moved));
  ASSERT_TRUE(m.ok());
  const double lref = half->reference_length;
  EXPECT_NEAR(m->coefficients.Cm - a.Cm, -a.CN * (0.6 - 0.2) / lref,
              1e-9 * std::abs(a.CN));
}

TEST(RobustnessTest, NonPhysicalStateNamesStepIterationAndCell) {
  const grid::StructuredGrid grid = flow::testing::PeriodicSquare(8);
  flow::FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const flow::IdealGas gas{1.4};
  const flow::Primitive inf = flow::FreestreamState(2.0, 1.4, 0.0, 0.0);
  flow::ResidualEvaluator residual(block, gas, {}, inf);
  time::LuSgsSolver lusgs(residual);
  std::vector<double> u(size_t(flow::kVars * block.StoredCells()));
  const flow::Conservative q = gas.ToConservative(inf);
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    for (int m = 0; m < flow::kVars; ++m) u[flow::kVars * c + m] = q[m];
  }
  // Negative internal energy in one cell.
  u[flow::kVars * block.Cell(3, 0, 5) + 4] = 0.1 * q[4] - 1.0;
  time::PseudoTimeControls inner;
  inner.cfl = 5.0;
  inner.cfl_start = 1.0;
  inner.cfl_ramp_iterations = 50;
  inner.max_iterations = 5;
  inner.residual_drop = 6.0;
  time::DualTimeStepper stepper(lusgs, inner, /*extrapolate_start=*/false);
  auto step = stepper.Step(u, 0.1);
  ASSERT_FALSE(step.ok());
  EXPECT_EQ(step.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(step.status().message(), HasSubstr("physical step 1"));
  EXPECT_THAT(step.status().message(), HasSubstr("iteration 1"));
  EXPECT_THAT(step.status().message(), HasSubstr("cell i=3 j=0 k=5"));
}

}  // namespace
}  // namespace dynderiv
