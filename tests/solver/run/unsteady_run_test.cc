// The time loop's handling of the inner iterations around the steady start.
#include <gtest/gtest.h>

#include "solver/run/history_channels.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

// The CFL ramp is the steady start's guard from a uniform flow; the first
// physical step starts from that converged flow. Ramped again (CFL 0.1 to
// 10 over 100 iterations), it stopped at its cap of 30 while every later
// step converged in 21–25.
TEST(UnsteadyRunTest, TheFirstPhysicalStepRunsAtTheFullCfl) {
  auto result = test::RunCaseJson(R"({"name": "ramp",
      "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                               "chord": 1}},
      "grid": {"axial": 32, "normal": 16, "wall_spacing": 0.02,
               "growth_limit": 1.3, "outer_distance": 3},
      "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.4}},
      "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}},
      "numerics": {"steps_per_cycle": 16, "cfl": 10, "cfl_start": 0.1,
                   "cfl_ramp_iterations": 100,
                   "inner_solver": "line_implicit",
                   "max_inner_iterations": 30},
      "identification": {"min_cycles": 2, "max_cycles": 2}})");
  ASSERT_TRUE(result.ok()) << result.status();
  const auto& iterations = result->history.Channel(channel::kInnerIterations);
  const auto& converged = result->history.Channel(channel::kInnerConverged);
  ASSERT_GT(converged.size(), 17u);
  // Row 0 is the steady start, which ramps: more than the ramp's length.
  EXPECT_GT(iterations[0], 100.0);
  for (size_t n = 1; n < converged.size(); ++n) {
    EXPECT_EQ(converged[n], 1.0) << "physical step " << n;
  }
}

}  // namespace
}  // namespace dynderiv::run
