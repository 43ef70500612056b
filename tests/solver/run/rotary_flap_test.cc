// The quasi-steady rotary derivative is the k → 0 limit of flapping
// (DESIGN.md rung 7): the steady looping flight at ±q against a flap at
// k = 0.05 with converged inner iterations, on bodies, where the round-1
// rotary case (a turning body in a straight wind, without the looping-
// flight terms) was 5 % (Cmq) and 18 % (CNq) off on the blunt cone.
// Tolerances are about twice the measured differences (or the issue's
// 1 % / 3 %, whichever is tighter).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "absl/strings/str_format.h"
#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

using Derivatives = std::map<std::string, double>;

// Line iterations, as for the measured values in the comments: at these
// tight targets (4 orders a step, 8 steady) they are cheaper than the
// default's switch to Newton (the blunt cone took about 1.9× as long with
// it, 3.6× on a loaded machine; docs/inner_solver.md).
Derivatives Run(const std::string& body, const std::string& motion) {
  auto result = test::RunCaseJson(absl::StrFormat(
      R"({"name": "rotary vs flap", %s, "motion": %s,
          "numerics": {"inner_solver": "line_implicit",
                       "cfl": 20, "steps_per_cycle": 32,
                       "max_inner_iterations": 300, "inner_residual_drop": 4,
                       "steady_residual_drop": 8,
                       "steady_max_iterations": 6000},
          "identification": {"min_cycles": 2, "max_cycles": 3,
                             "methods": ["integral"]}})",
      body, motion));
  EXPECT_TRUE(result.ok()) << result.status();
  Derivatives d;
  if (!result.ok()) return d;
  EXPECT_TRUE(result->converged);
  for (const auto& x : result->identification.derivatives) d[x.name] = x.value;
  return d;
}

void ExpectRotaryIsFlapLimit(const std::string& body, double cm_tolerance,
                             double cn_tolerance) {
  // The default rate (the table's 0.001): the linear limit the forced
  // motions measure.
  const Derivatives rotary = Run(body, R"({"rotary": {}})");
  const Derivatives flap =
      Run(body, R"({"flap": {"amplitude_deg": 1, "reduced_frequency": 0.05}})");
  ASSERT_EQ(rotary.count("Cm_q"), 1u);
  ASSERT_EQ(rotary.count("CN_q"), 1u);
  ASSERT_EQ(flap.count("Cm_q"), 1u);
  ASSERT_EQ(flap.count("CN_q"), 1u);
  std::printf("Cm_q rotary %.6f flap %.6f; CN_q rotary %.6f flap %.6f\n",
              rotary.at("Cm_q"), flap.at("Cm_q"), rotary.at("CN_q"),
              flap.at("CN_q"));
  EXPECT_NEAR(rotary.at("Cm_q"), flap.at("Cm_q"),
              cm_tolerance * std::abs(flap.at("Cm_q")));
  EXPECT_NEAR(rotary.at("CN_q"), flap.at("CN_q"),
              cn_tolerance * std::abs(flap.at("CN_q")));
}

// The 10° blunt cone of the method's paper (nose radius 0.3 of the base
// radius) at Mach 4, coarse grid. Measured 2026-12-16: Cmq rotary −0.73872
// against flap −0.73987 (0.16 %), CNq 0.50595 against 0.50753 (0.31 %);
// round 1's frozen-grid rotary (q = 0.01) gave −0.77541 and 0.60034.
TEST(RotaryFlapTest, BluntConeMach4) {
  ExpectRotaryIsFlapLimit(
      R"("geometry": {"blunt_cone": {"half_angle_deg": 10, "nose_radius": 0.15,
                                     "base_radius": 0.5}},
         "grid": {"axial": 32, "circumferential": 8, "normal": 24,
                  "half_body": true, "wall_spacing": 0.004,
                  "growth_limit": 1.25},
         "flow": {"mach": 4}, "reference": {"moment_center": {"x": 1.0}})",
      0.005, 0.01);
}

// The ANSR demo grid (5 calibers, Mach 2.5, moment centre at 3 calibers).
// Measured 2026-12-16: Cmq rotary −8.33525 against flap −8.31859 (0.20 %),
// CNq 1.11763 against 1.13163 (1.2 %); round 1's rotary gave −8.30624 and
// 1.05295 (7 % on CNq).
TEST(RotaryFlapTest, AnsrDemoGrid) {
  ExpectRotaryIsFlapLimit(
      R"("geometry": {"ogive_cylinder": {"diameter": 1,
                      "nose_length_calibers": 3, "total_length_calibers": 5}},
         "grid": {"axial": 40, "circumferential": 16, "normal": 32,
                  "half_body": true, "wall_spacing": 0.004,
                  "growth_limit": 1.2},
         "flow": {"mach": 2.5}, "reference": {"moment_center": {"x": 3.0}})",
      0.01, 0.03);
}

}  // namespace
}  // namespace dynderiv::run
