#include "solver/time/cauchy_test.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::time {
namespace {

// Outputs converging geometrically with ratio 0.6 (slower than the rate
// estimate takes): over a window of 3 their changes are
// (0.6⁻³ − 1)·0.6ⁿ = 3.63·0.6ⁿ and 0.25 of that, both 1.81·0.6ⁿ of their
// scales, which is at most 1e-3 first at n = 15.
TEST(CauchyTestTest, SettlesWhenTheChangeOverTheWindowIsSmall) {
  CauchyTest test(3, 1e-3);
  test.Begin({2.0, 0.5});
  int settled_at = 0;
  for (int n = 1; n <= 60 && settled_at == 0; ++n) {
    const double e = std::pow(0.6, n);
    if (test.Add({1.0 - e, 0.25 * (1.0 + e)})) settled_at = n;
  }
  EXPECT_EQ(settled_at, 15);
  EXPECT_LE(test.relative_change(), 1e-3);
}

// A Newton iteration's loads: one jump, then changes falling by orders. The
// rate estimate settles them with the fourth value; the window of 5 would
// wait for the sixth.
TEST(CauchyTestTest, LoadsConvergingFastSettleBeforeTheWindowFills) {
  CauchyTest test(5, 1e-3);
  test.Begin({1.0});
  EXPECT_FALSE(test.Add({0.0}));
  EXPECT_FALSE(test.Add({1.0}));
  EXPECT_FALSE(test.Add({1.01}));
  EXPECT_TRUE(test.Add({1.0101}));
  // d₃·ρ/(1 − ρ) with ρ = 0.01.
  EXPECT_NEAR(test.relative_change(), 1e-4 * 0.01 / 0.99, 1e-12);
}

// A small change after a large one is no rate: 1 → 1.6 did not shrink the
// change 0 → 1 by half, so 1.6 → 1.6001 proves nothing and the window
// decides.
TEST(CauchyTestTest, OneSmallChangeAloneDoesNotSettle) {
  CauchyTest test(5, 1e-3);
  test.Begin({1.0});
  for (double v : {0.0, 1.0, 1.6, 1.6001, 1.6002}) EXPECT_FALSE(test.Add({v}));
  EXPECT_NEAR(test.relative_change(), 1.6002, 1e-12);
  // Nor does a slow linear convergence (ρ = 0.9) with a small last change.
  test.Begin({1.0});
  double v = 0.0, d = 1e-3;
  for (int n = 0; n < 5; ++n, d *= 0.9) EXPECT_FALSE(test.Add({v += d}));
}

TEST(CauchyTestTest, NotSettledBeforeTheWindowFills) {
  CauchyTest test(5, 0.1);
  test.Begin({1.0});
  for (int n = 0; n < 5; ++n) EXPECT_FALSE(test.Add({1.0}));
  EXPECT_TRUE(test.Add({1.0}));
  EXPECT_EQ(test.relative_change(), 0.0);
}

TEST(CauchyTestTest, UnknownScalesAreNotTestedAndNaNNeverSettles) {
  CauchyTest test(2, 1e-6);
  test.Begin({0.0, 0.0});
  EXPECT_TRUE(test.Add({1.0, 5.0}));  // nothing to test
  test.Begin({1.0, 0.0});
  for (int n = 0; n < 4; ++n) EXPECT_FALSE(test.Add({NAN, 1.0}));
  EXPECT_TRUE(std::isinf(test.relative_change()));
  // Begin starts over: the old values are gone.
  test.Begin({1.0, 1.0});
  EXPECT_FALSE(test.Add({1.0, 1.0}));
  EXPECT_FALSE(test.Add({1.0, 1.0}));
  EXPECT_TRUE(test.Add({1.0, 1.0}));
}

}  // namespace
}  // namespace dynderiv::time
