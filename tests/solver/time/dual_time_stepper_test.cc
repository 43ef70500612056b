// The extrapolated start of a physical step: with Uⁿ⁺¹ started from
// 2Uⁿ − Uⁿ⁻¹ the first inner residual of a BDF2 step is O(Δt) (the start is
// O(Δt²) from the solution, divided by Δt), against O(1) from Uⁿ. An
// entropy wave convecting through a periodic square shows the order.
#include "solver/time/dual_time_stepper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/line_implicit_solver.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::time {
namespace {

using flow::kVars;

// The third step (the second BDF2 step) of the wave ρ = 1 + 0.2·sin(2πx/10),
// u = 1, p = 1 on a 24² grid.
StepReport ThirdStep(double dt, bool extrapolate, double floor = 0.0) {
  const grid::StructuredGrid grid = flow::testing::PeriodicSquare(24);
  flow::FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const flow::IdealGas gas{1.4};
  flow::SchemeOptions scheme;
  scheme.limiter = flow::SchemeOptions::Limiter::kNone;
  flow::ResidualEvaluator residual(block, gas, scheme,
                                   flow::FreestreamState(0.8, 1.4, 0, 0));
  LineImplicitSolver solver(residual, LineRelaxationOptions{2, 1, 0.2});
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    const flow::Conservative q = gas.ToConservative({1.0, 1.0, 0, 0, 1.0});
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  for (int k = 0; k < block.ck(); ++k) {
    for (int i = 0; i < block.ci(); ++i) {
      const double x = block.CentreReference(i, 0, k).x();
      const double rho = 1.0 + 0.2 * std::sin(2 * std::numbers::pi * x / 10);
      const flow::Conservative q = gas.ToConservative({rho, 1.0, 0, 0, 1.0});
      for (int m = 0; m < kVars; ++m) u[kVars * block.Cell(i, 0, k) + m] = q[m];
    }
  }
  PseudoTimeControls inner;
  inner.cfl = 50.0;
  inner.max_iterations = 60;
  inner.residual_drop = 8.0;
  DualTimeStepper stepper(solver, inner, extrapolate);
  StepReport third;
  stepper.set_reference_floor(floor);
  for (int s = 1; s <= 3; ++s) {
    auto report = stepper.Step(u, dt);
    EXPECT_TRUE(report.ok()) << report.status();
    if (!report.ok()) return third;
    third = *report;
  }
  return third;
}

double ThirdStepStartResidual(double dt, bool extrapolate) {
  return ThirdStep(dt, extrapolate).start_residual;
}

double ThirdStepReference(double dt, bool extrapolate) {
  return ThirdStep(dt, extrapolate).initial_residual;
}

TEST(DualTimeStepperTest, ExtrapolatedStartResidualIsFirstOrderInTheStep) {
  const double dt = 0.2;
  const double previous[2] = {ThirdStepStartResidual(dt, false),
                              ThirdStepStartResidual(dt / 2, false)};
  const double extrapolated[2] = {ThirdStepStartResidual(dt, true),
                                  ThirdStepStartResidual(dt / 2, true)};
  std::printf("start residual from Un: %.3e %.3e; extrapolated: %.3e %.3e\n",
              previous[0], previous[1], extrapolated[0], extrapolated[1]);
  EXPECT_NEAR(std::log2(previous[0] / previous[1]), 0.0, 0.2);
  EXPECT_NEAR(std::log2(extrapolated[0] / extrapolated[1]), 1.0, 0.2);
  EXPECT_LT(extrapolated[0], 0.2 * previous[0]);
}

// The drop is measured from R*(Uⁿ) either way, so a step started better
// reports that reference, not its own smaller first residual.
TEST(DualTimeStepperTest, DropIsMeasuredFromTheResidualOfThePreviousLevel) {
  const double dt = 0.2;
  EXPECT_NEAR(ThirdStepReference(dt, true) / ThirdStepReference(dt, false), 1.0,
              1e-6);
}

// The cycle-wide floor raises the reference of an extrapolated step; the
// "previous" start keeps round 1's rule and measures from its own first
// residual whatever the floor.
TEST(DualTimeStepperTest, TheFloorRaisesTheReferenceOnlyWithTheExtrapolation) {
  const double dt = 0.2, floor = 10.0;
  const StepReport plain = ThirdStep(dt, true);
  const StepReport floored = ThirdStep(dt, true, floor);
  ASSERT_LT(plain.initial_residual, floor);
  EXPECT_NEAR(floored.orders_dropped,
              std::log10(floor / floored.final_residual), 1e-9);
  EXPECT_LT(floored.inner_iterations, plain.inner_iterations);
  const StepReport previous = ThirdStep(dt, false, floor);
  EXPECT_NEAR(previous.orders_dropped,
              std::log10(previous.start_residual / previous.final_residual),
              1e-9);
}

}  // namespace
}  // namespace dynderiv::time
