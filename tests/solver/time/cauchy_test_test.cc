#include "solver/time/cauchy_test.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::time {
namespace {

// Outputs converging geometrically with ratio ½: over a window of 3 their
// changes are 7·2⁻ⁿ and 0.25·7·2⁻ⁿ, both 3.5·2⁻ⁿ of their scales, which is
// at most 1e-3 first at n = 12.
TEST(CauchyTestTest, SettlesWhenTheChangeOverTheWindowIsSmall) {
  CauchyTest test(3, 1e-3);
  test.Begin({2.0, 0.5});
  int settled_at = 0;
  for (int n = 1; n <= 40 && settled_at == 0; ++n) {
    const double e = std::pow(0.5, n);
    if (test.Add({1.0 - e, 0.25 * (1.0 + e)})) settled_at = n;
  }
  EXPECT_EQ(settled_at, 12);
  EXPECT_LE(test.relative_change(), 1e-3);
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
