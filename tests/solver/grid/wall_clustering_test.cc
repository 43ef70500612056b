#include "solver/grid/wall_clustering.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

TEST(WallClusteringTest, FirstSpacingExactAndOneGrowthRatio) {
  auto s = GeometricDistribution(
      5.0, {.cells = 48, .first_spacing = 1e-3, .growth_limit = 1.25});
  ASSERT_TRUE(s.ok()) << s.status();
  ASSERT_EQ(s->size(), 49u);
  EXPECT_EQ((*s)[0], 0.0);
  EXPECT_EQ((*s)[48], 5.0);
  EXPECT_NEAR((*s)[1], 1e-3, 1e-18);
  const double q = ((*s)[2] - (*s)[1]) / (*s)[1];
  EXPECT_LE(q, 1.25);
  for (int k = 2; k < 48; ++k) {
    EXPECT_NEAR(((*s)[k + 1] - (*s)[k]) / ((*s)[k] - (*s)[k - 1]), q, 1e-9);
  }
}

TEST(WallClusteringTest, TooFewCellsNamesTheFieldsAndTheRemedy) {
  auto s = GeometricDistribution(
      6.6, {.cells = 48, .first_spacing = 1e-3, .growth_limit = 1.15});
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.status().message(), HasSubstr("grid.normal = 48"));
  EXPECT_THAT(s.status().message(), HasSubstr("grid.growth_limit = 1.15"));
  // 1e-3·(1.15ⁿ − 1)/0.15 >= 6.6 first at n = 50.
  EXPECT_THAT(s.status().message(), HasSubstr("grid.normal >= 50"));
  auto needed = GeometricDistribution(
      6.6, {.cells = 50, .first_spacing = 1e-3, .growth_limit = 1.15});
  EXPECT_TRUE(needed.ok());
}

TEST(WallClusteringTest, SpacingTooLargeForTheLine) {
  auto s = GeometricDistribution(
      1.0, {.cells = 20, .first_spacing = 0.1, .growth_limit = 1.15});
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.status().message(), HasSubstr("grid.wall_spacing"));
}

}  // namespace
}  // namespace dynderiv::grid
