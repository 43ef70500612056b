// The wake block in Euler flow: a cone-cylinder at Mach 2 and α = 2° with
// the region behind its base converges, its forebody loads (the total less
// the base's part) equal those of the forebody-only grid, where nothing
// behind the base reaches forward in supersonic flow (within 0.5 %), and
// the base is sucked (p_b < p∞). The base pressure of an Euler solution is
// set by the grid's dissipation, not by a boundary layer: it is printed,
// not compared with the turbulent correlations (RANS is for that).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "absl/strings/str_format.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

absl::StatusOr<CaseResult> Steady(double wake_length) {
  return test::RunCaseJson(absl::StrFormat(
      R"({"name": "cone-cylinder",
          "geometry": {"cone_cylinder": {"diameter": 1,
              "nose_length_calibers": 2.84, "total_length_calibers": 6}},
          "grid": {"axial": 32, "circumferential": 8, "normal": 32,
                   "half_body": true, "wall_spacing": 0.004,
                   "growth_limit": 1.2, "wake_length": %g},
          "flow": {"mach": 2, "alpha_deg": 2},
          "reference": {"moment_center": {"x": 3}},
          "numerics": {"steady_residual_drop": 8}})",
      wake_length));
}

TEST(WakeFlowTest, ForebodyLoadsAreTheForebodyGridsAndTheBaseIsSucked) {
  auto forebody = Steady(0.0);
  auto wake = Steady(3.0);
  ASSERT_TRUE(forebody.ok()) << forebody.status();
  ASSERT_TRUE(wake.ok()) << wake.status();
  EXPECT_TRUE(forebody->converged);
  EXPECT_TRUE(wake->converged);
  EXPECT_FALSE(forebody->base_coefficients.has_value());
  ASSERT_TRUE(wake->base_coefficients.has_value());
  const loads::Coefficients& all = wake->coefficients;
  const loads::Coefficients& base = *wake->base_coefficients;
  const loads::Coefficients& alone = forebody->coefficients;
  EXPECT_NEAR(all.CN - base.CN, alone.CN, 0.005 * std::abs(alone.CN));
  EXPECT_NEAR(all.Cm - base.Cm, alone.Cm, 0.005 * std::abs(alone.Cm));
  EXPECT_NEAR(all.CA - base.CA, alone.CA, 0.005 * std::abs(alone.CA));
  // Sref is the base's area: CA_base = (p∞ − p_b)/q∞.
  const double pressure_ratio = 1.0 - base.CA * 1.4 * 4.0 / 2.0;
  std::printf("base pressure p_b/p_inf = %.3f (base CA %.4f)\n", pressure_ratio,
              base.CA);
  EXPECT_GT(base.CA, 0.0);
  EXPECT_LT(pressure_ratio, 1.0);
  EXPECT_GT(pressure_ratio, 0.0);
}

}  // namespace
}  // namespace dynderiv::run
