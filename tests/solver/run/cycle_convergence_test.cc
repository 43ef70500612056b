#include "solver/run/cycle_convergence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::run {
namespace {

TEST(CycleConvergenceTest, TheFirstCycleHasNothingToCompareWith) {
  CycleConvergence c(0.01);
  EXPECT_FALSE(c.Add({-0.5, 0.2}));
  EXPECT_EQ(c.cycles_identified(), 1);
  EXPECT_TRUE(c.Add({-0.5, 0.2}));
}

TEST(CycleConvergenceTest, RelativeChangeAgainstTheTolerance) {
  CycleConvergence c(0.01);
  c.Add({-0.5, 0.2});
  EXPECT_FALSE(c.Add({-0.5, 0.21}));  // 5 % on the second
  EXPECT_TRUE(c.Add({-0.501, 0.2099}));
  EXPECT_NEAR(RelativeChange({-0.5, 0.21}, {-0.5, 0.2}), 0.05, 1e-15);
}

// A derivative that is nearly zero is judged against 1 % of the largest.
TEST(CycleConvergenceTest, AVanishingValueDoesNotBlock) {
  EXPECT_NEAR(RelativeChange({-1.0, 2e-5}, {-1.0, 1e-5}), 1e-3, 1e-15);
  CycleConvergence c(0.01);
  c.Add({-1.0, 1e-5});
  EXPECT_TRUE(c.Add({-1.0, 2e-5}));
}

TEST(CycleConvergenceTest, ListsThatDoNotMatchNeverConverge) {
  EXPECT_TRUE(std::isinf(RelativeChange({1.0}, {1.0, 2.0})));
  EXPECT_TRUE(std::isinf(RelativeChange({}, {})));
  CycleConvergence c(0.5);
  c.Add({1.0, 2.0});
  EXPECT_FALSE(c.Add({1.0}));
}

TEST(CycleConvergenceTest, ARestoredStateDecidesAsTheOriginal) {
  CycleConvergence original(0.01);
  original.Add({-0.5, 0.2});
  CycleConvergence restored(0.01);
  restored.Restore(original.state());
  EXPECT_EQ(restored.cycles_identified(), 1);
  EXPECT_EQ(restored.Add({-0.5001, 0.2}), original.Add({-0.5001, 0.2}));
  EXPECT_TRUE(restored.converged());
}

}  // namespace
}  // namespace dynderiv::run
