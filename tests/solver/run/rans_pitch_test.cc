// The coarse version of docs/ansr_rans_study.py: the ANSR 5-caliber body in
// RANS (SA, Mach 2.5, Re_d 1.17e6) pitching 1° about 3 calibers at k = 0.1
// on the study's coarsest grid family (here 16 × 8 × 32, y⁺ 1.5), with
// what a coarse grid can show against independent references on the same
// grid: steady RANS solutions at α = 0 and ±1°.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "absl/strings/str_format.h"
#include "solver/run/history_channels.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

constexpr char kBody[] = R"("geometry": {"ogive_cylinder": {"diameter": 1,
      "nose_length_calibers": 3, "total_length_calibers": 5}},
    "grid": {"axial": 16, "circumferential": 8, "normal": 32,
             "half_body": true, "wall_spacing": 3e-5, "growth_limit": 1.5},
    "reference": {"moment_center": {"x": 3}})";

absl::StatusOr<CaseResult> Steady(double alpha_deg) {
  return test::RunCaseJson(absl::StrFormat(
      R"({"name": "steady", %s,
          "flow": {"mach": 2.5, "model": "RANS_SA", "reynolds": 1.17e6,
                   "temperature_k": 288.15, "alpha_deg": %g},
          "numerics": {"steady_residual_drop": 8}})",
      kBody, alpha_deg));
}

TEST(RansPitchTest, ConvergedStepsGiveTheSteadySlopesAndFriction) {
  auto pitch = test::RunCaseJson(absl::StrFormat(
      R"({"name": "pitch", %s,
          "flow": {"mach": 2.5, "model": "RANS_SA", "reynolds": 1.17e6,
                   "temperature_k": 288.15},
          "motion": {"pitch": {"amplitude_deg": 1,
                               "reduced_frequency": 0.1}},
          "numerics": {"steps_per_cycle": 24},
          "identification": {"min_cycles": 2, "max_cycles": 3,
                             "convergence_tolerance": 0.02,
                             "methods": ["integral"]}})",
      kBody));
  ASSERT_TRUE(pitch.ok()) << pitch.status();
  auto zero = Steady(0.0), up = Steady(1.0), down = Steady(-1.0);
  for (const auto* s : {&zero, &up, &down}) {
    ASSERT_TRUE(s->ok()) << s->status();
    ASSERT_TRUE((*s)->converged);
  }

  // Every physical step converges (3.5 orders, the loads settled), and in
  // few iterations: with ν̃ stepped at the base CFL and its whole step
  // (before 2026-12-18) they took 27.1 on average, up to 36; now 12.3.
  const ident::TimeHistory& h = pitch->history;
  const auto& iterations = h.Channel(channel::kInnerIterations);
  const auto& converged = h.Channel(channel::kInnerConverged);
  ASSERT_EQ(pitch->steps, 72);
  double sum = 0.0;
  for (size_t n = 1; n < converged.size(); ++n) {
    EXPECT_EQ(converged[n], 1.0) << "physical step " << n;
    sum += iterations[n];
  }
  EXPECT_LT(sum / double(converged.size() - 1), 16.0);

  // The in-phase part of the response is the static slope, up to terms of
  // order k² (measured: CN_alpha +1.4 %, Cm_alpha −0.5 %).
  std::map<std::string, double> d;
  for (const auto& x : pitch->identification.derivatives) d[x.name] = x.value;
  const double radian = std::numbers::pi / 180.0;
  const double cn_alpha =
      (up->coefficients.CN - down->coefficients.CN) / (2.0 * radian);
  const double cm_alpha =
      (up->coefficients.Cm - down->coefficients.Cm) / (2.0 * radian);
  EXPECT_NEAR(d["CN_alpha"], cn_alpha, 0.03 * cn_alpha);
  EXPECT_NEAR(d["Cm_alpha"], cm_alpha, 0.03 * cm_alpha);
  // Statically unstable about 3 calibers, and damped.
  EXPECT_GT(cm_alpha, 0.0);
  EXPECT_LT(d["Cm_q_plus_alphadot"], 0.0);

  // Friction axial force is even in α: over a cycle, sin² averages ½, so
  // its mean is the steady value at α = 0 plus half the change to ±1°
  // (the steady pair agrees to 1e-9). The change is 4.5e-4 of the value;
  // the mean matched this to 9e-8, half a percent of the change.
  const double ca0 = zero->viscous_coefficients->CA;
  const double ca1 =
      0.5 * (up->viscous_coefficients->CA + down->viscous_coefficients->CA);
  const auto& ca_friction = h.Channel(channel::kCAFriction);
  const size_t per_cycle = 24;
  double mean = 0.0;
  for (size_t n = ca_friction.size() - per_cycle; n < ca_friction.size(); ++n) {
    mean += ca_friction[n] / double(per_cycle);
  }
  ASSERT_GT(std::abs(ca1 - ca0), 1e-4 * ca0);
  EXPECT_NEAR(mean, ca0 + 0.5 * (ca1 - ca0), 0.1 * std::abs(ca1 - ca0));
}

}  // namespace
}  // namespace dynderiv::run
