// Lift and drag of a moving body are its body-axis forces seen from the
// wind it meets: CD = CA cos α + CN sin α, CL = CN cos α − CA sin α with the
// instantaneous α (β = 0). Round 1 rotated the force into inertial axes
// and then by α again, which counts a pitching body's angle twice.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

TEST(WindAxesTest, PitchingHistoryLiftAndDragFollowTheInstantaneousAngle) {
  auto result = test::RunCaseJson(
      R"({"name": "wind axes", "geometry": {"section": {"shape": "DIAMOND",
          "thickness_ratio": 0.05, "chord": 1}},
          "grid": {"axial": 32, "normal": 16, "wall_spacing": 0.02,
                   "growth_limit": 1.3, "outer_distance": 3},
          "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.4}},
          "motion": {"pitch": {"mean_deg": 2, "amplitude_deg": 4,
                               "reduced_frequency": 0.2}},
          "numerics": {"steps_per_cycle": 16, "cfl": 10,
                       "max_inner_iterations": 6, "steady_residual_drop": 2},
          "identification": {"min_cycles": 1, "max_cycles": 1}})");
  ASSERT_TRUE(result.ok()) << result.status();
  const ident::TimeHistory& h = result->history;
  ASSERT_EQ(h.size(), 17u);  // the steady start and one cycle of 16 steps
  const auto& alpha = h.Channel("alpha_deg");
  const auto& ca = h.Channel("CA");
  const auto& cn = h.Channel("CN");
  const auto& cl = h.Channel("CL");
  const auto& cd = h.Channel("CD");
  double largest_alpha = 0.0;
  for (size_t i = 0; i < h.size(); ++i) {
    const double a = alpha[i] * std::numbers::pi / 180.0;
    largest_alpha = std::max(largest_alpha, std::abs(a));
    EXPECT_NEAR(cd[i], ca[i] * std::cos(a) + cn[i] * std::sin(a), 1e-12)
        << "row " << i;
    EXPECT_NEAR(cl[i], cn[i] * std::cos(a) - ca[i] * std::sin(a), 1e-12)
        << "row " << i;
  }
  // The check means something only where the angle is far from zero.
  EXPECT_GT(largest_alpha, 5.0 * std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace dynderiv::run
