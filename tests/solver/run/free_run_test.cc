// Free vibration through the runner on a tiny section: a response that
// never oscillates is the large-damping modal (a result, not an error), and
// a time step that resolves fewer than 16 steps per oscillation cycle is
// reported as a warning naming numerics.time_step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "absl/strings/str_format.h"
#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

absl::StatusOr<CaseResult> RunFree(double inertia, double damping,
                                   double duration, double dt) {
  auto spec = spec::ParseCaseJson(
      absl::StrFormat(
          R"({"name": "free", "geometry": {"section": {"shape": "DIAMOND",
              "thickness_ratio": 0.03, "chord": 1}},
              "grid": {"axial": 32, "normal": 16, "wall_spacing": 0.02,
                       "growth_limit": 1.3, "outer_distance": 3},
              "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.3}},
              "motion": {"free": {"initial_deg": 2, "inertia": %g,
                                  "damping": %g, "duration": %g}},
              "numerics": {"cfl": 10, "max_inner_iterations": 30,
                           "steady_residual_drop": 2, "time_step": %g},
              "identification": {"methods": ["regression"]}})",
          inertia, damping, duration, dt),
      "free");
  EXPECT_TRUE(spec.ok()) << spec.status();
  auto setup = test::ResolvedFlow(*spec);
  EXPECT_TRUE(setup.ok()) << setup.status();
  auto plan = test::ResolvedPlan(*spec);
  EXPECT_TRUE(plan.ok()) << plan.status();
  return RunCase(*setup, *plan, RunControls());
}

TEST(FreeRunTest, NeverOscillatingIsTheLargeDampingModal) {
  // c* = 4 above the critical 2·√(−Cmα·I*) ≈ 1.7: roots near −0.1, −1.9.
  auto r = RunFree(2.0, 4.0, 40.0, 0.2);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->identification.regime, "overdamped");
  EXPECT_FALSE(r->identification.derivatives.empty());
  // The angle decays monotonically towards trim: no sign change of θ'.
  const auto& theta = r->history.Channel("theta_deg");
  for (size_t n = 2; n < theta.size(); ++n) {
    ASSERT_LE(theta[n], theta[n - 1] + 1e-12) << n;
  }
}

TEST(FreeRunTest, LightStructureStaysStable) {
  // I* = 0.3 is comparable to the fluid's own inertia: fed the moments of
  // the unconverged inner iterates unrelaxed, the structure swung to −75°
  // and the flow lost positivity. Relaxed, the release decays.
  auto r = RunFree(0.3, 0.0, 15.0, 0.5);
  ASSERT_TRUE(r.ok()) << r.status();
  for (double theta : r->history.Channel("theta_deg")) {
    ASSERT_LE(std::abs(theta), 2.0 + 1e-9);
  }
}

TEST(FreeRunTest, CoarseTimeStepIsWarnedAbout) {
  // I* = 1: ν ≈ √0.41 ≈ 0.64, a period of about 9.8 — at Δt = 0.8 fewer
  // than 14 steps a cycle.
  auto r = RunFree(1.0, 0.0, 40.0, 0.8);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_THAT(r->warnings,
              Contains(HasSubstr("numerics.time_step = 0.8 resolves only")));
}

}  // namespace
}  // namespace dynderiv::run
