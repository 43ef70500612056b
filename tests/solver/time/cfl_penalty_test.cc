// The SER CFL's overshoot penalty: rises halve it, falls give it back, so a
// passing rise costs a few iterations and no more, while a cycle that
// makes no progress is still damped.
#include "solver/time/cfl_penalty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dynderiv::time {
namespace {

double FactorAfter(const std::vector<double>& residuals) {
  CflPenalty penalty;
  for (size_t n = 1; n < residuals.size(); ++n) {
    penalty.Observe(residuals[n], residuals[n - 1]);
  }
  return penalty.factor();
}

TEST(CflPenaltyTest, OneOvershootIsGivenBackOnceTheResidualFalls) {
  // The blunt cone's dual-time steps: one rise, then a steady fall. With
  // the old dual-time rule (halve, never give back) the factor stayed at
  // 1/2 for the rest of the step, and three such rises put Newton on its
  // CFL floor.
  EXPECT_EQ(FactorAfter({1.0, 2.0}), 0.5);
  EXPECT_EQ(FactorAfter({1.0, 2.0, 1.0, 0.5}), 1.0);
  EXPECT_EQ(FactorAfter({1.0, 2.0, 4.0, 2.0}), 0.375);
}

TEST(CflPenaltyTest, RisesUnderTheToleranceAreNoOvershoot) {
  // A limiter chattering: +5 % then −10 %, the pair still falling.
  std::vector<double> r = {1.0};
  for (int n = 0; n < 50; ++n) {
    r.push_back(r.back() * 1.05);
    r.push_back(r.back() * 0.90);
  }
  EXPECT_EQ(FactorAfter(r), 1.0);
  // Just above the tolerance each rise counts.
  EXPECT_EQ(FactorAfter({1.0, 1.0 * CflPenalty::kTolerance * 1.001}), 0.5);
}

TEST(CflPenaltyTest, ACycleWithoutProgressIsStillDamped) {
  // The split ramp's two-cycle: 30 % up and down, no progress. Each pair
  // costs a quarter, so the CFL falls until the pseudo-time term damps the
  // cycle (the test's 20 pairs: 0.75^20 ≈ 0.003).
  std::vector<double> r = {1.0};
  for (int n = 0; n < 20; ++n) {
    r.push_back(1.3);
    r.push_back(1.0);
  }
  EXPECT_NEAR(FactorAfter(r), std::pow(0.75, 20), 1e-12);
  EXPECT_LT(FactorAfter(r), 0.01);
}

TEST(CflPenaltyTest, ResetStartsASolveUnpenalized) {
  CflPenalty penalty;
  penalty.Observe(2.0, 1.0);
  penalty.Observe(4.0, 2.0);
  ASSERT_EQ(penalty.factor(), 0.25);
  penalty.Reset();
  EXPECT_EQ(penalty.factor(), 1.0);
}

}  // namespace
}  // namespace dynderiv::time
