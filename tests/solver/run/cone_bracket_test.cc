// A sanity bracket, not a target (DESIGN.md rung 6): the 10° sharp cone in
// forced pitch about 0.6 L at Mach 4 and 6. Slender-body theory (no Mach
// dependence, no shock) and modified Newtonian theory (the hypersonic
// limit, no memory) bound the normal-force slope and the pitch damping
// from either side; the static moment of the Euler solution lies a little
// beyond the Newtonian one, so it is judged "near": within 15 % of the
// nearer estimate. Measured (32 × 16 × 32 half body): M 4 — CNα 1.840
// (N 1.738, SBT 2), Cmα −0.458 (N −0.431, SBT −0.378), Cmq+Cmα̇ −1.370
// (N −0.932, SBT −2.573); M 6 — CNα 1.865, Cmα −0.468 (N −0.437),
// Cmq+Cmα̇ −1.329 (N −0.946).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "absl/strings/str_format.h"
#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::run {
namespace {

using Values = std::map<std::string, double>;

void CheckBracket(double mach) {
  auto spec = spec::ParseCaseJson(
      absl::StrFormat(
          R"({"name": "cone", "geometry": {"sharp_cone": {"half_angle_deg": 10,
              "length": 1}},
              "grid": {"axial": 32, "circumferential": 16, "normal": 32,
                       "half_body": true, "wall_spacing": 0.01,
                       "growth_limit": 1.25},
              "flow": {"mach": %g}, "reference": {"moment_center": {"x": 0.6}},
              "motion": {"pitch": {"amplitude_deg": 1,
                                   "reduced_frequency": 0.1}},
              "numerics": {"cfl": 20, "steps_per_cycle": 32,
                           "max_inner_iterations": 40,
                           "inner_residual_drop": 2.5,
                           "steady_residual_drop": 5},
              "identification": {"min_cycles": 2, "max_cycles": 4,
                                 "methods": ["integral"]}})",
          mach),
      "cone");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  auto result = RunCase(resolved->flow, resolved->plan, RunControls());
  ASSERT_TRUE(result.ok()) << result.status();
  Values cfd;
  for (const auto& d : result->identification.derivatives) {
    cfd[d.name] = d.value;
  }
  ASSERT_EQ(resolved->estimates.size(), 2u);
  std::map<std::string, Values> theory;
  for (const auto& e : resolved->estimates) {
    for (const auto& d : e.derivatives) theory[e.theory][d.name] = d.value;
  }
  for (const char* name : {"CN_alpha", "Cm_alpha", "Cm_q_plus_alphadot"}) {
    const double n = theory["newtonian"][name];
    const double s = theory["slender_body"][name];
    std::printf("M %g %s: CFD %.4f, Newtonian %.4f, slender-body %.4f\n", mach,
                name, cfd.at(name), n, s);
    const double lo = std::min(n, s), hi = std::max(n, s);
    if (std::string(name) == "Cm_alpha") {
      const double nearer =
          std::abs(cfd[name] - n) < std::abs(cfd[name] - s) ? n : s;
      EXPECT_NEAR(cfd[name], nearer, 0.15 * std::abs(nearer)) << name;
    } else {
      EXPECT_GE(cfd[name], lo) << name;
      EXPECT_LE(cfd[name], hi) << name;
    }
  }
}

TEST(ConeBracketTest, Mach4) { CheckBracket(4.0); }
TEST(ConeBracketTest, Mach6) { CheckBracket(6.0); }

}  // namespace
}  // namespace dynderiv::run
