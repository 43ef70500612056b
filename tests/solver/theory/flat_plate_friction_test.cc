// The flat-plate friction estimates behind grid.target_y_plus, against
// other correlations of the same flows.
#include "solver/theory/flat_plate_friction.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::theory {
namespace {

TEST(FlatPlateFrictionTest, TurbulentEstimateAgreesWithOtherCorrelations) {
  for (const double re : {1e5, 1e6, 1e7, 1e8}) {
    const double cf = FlatPlateSkinFriction(re, true);
    // Prandtl–Schlichting's (2·log10 Re − 0.65)^−2.3: within 3 %.
    EXPECT_NEAR(cf, std::pow(2.0 * std::log10(re) - 0.65, -2.3), 0.03 * cf)
        << re;
  }
  // The 1/7-power law near Re = 1e6, where it holds.
  EXPECT_NEAR(FlatPlateSkinFriction(1e6, true), 0.027 / std::pow(1e6, 1.0 / 7),
              0.01 * 0.00375);
  EXPECT_DOUBLE_EQ(FlatPlateSkinFriction(1e4, false), 0.664 / 100.0);
}

TEST(FlatPlateFrictionTest, SpacingAndYPlusAreInverse) {
  for (const bool turbulent : {false, true}) {
    const double ds = WallSpacingForYPlus(2.5, 3e6, turbulent);
    EXPECT_NEAR(YPlusOfWallSpacing(ds, 3e6, turbulent), 2.5, 1e-12);
  }
  // Laminar, Re = 1e6: Δs = 1/(Re·√(0.332e-3)).
  EXPECT_NEAR(WallSpacingForYPlus(1.0, 1e6, false),
              1.0 / (1e6 * std::sqrt(0.332e-3)), 1e-15);
}

}  // namespace
}  // namespace dynderiv::theory
