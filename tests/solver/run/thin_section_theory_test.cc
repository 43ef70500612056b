// The whole chain — grid, moving-grid Euler solver, dual time stepping,
// motion, identification — against linearized supersonic theory for thin
// sections at Mach 2 and low reduced frequency (DESIGN.md rung 5), and the
// method's own consistency checks (rung 7): superposition of flap and
// plunge against pitch, quasi-steady rotary against flap, free vibration
// against forced pitching at the free frequency.
//
// Thickness enters the Euler results at first order in t for the rate
// derivatives (and through Busemann's couple for Cmα), so each quantity is
// computed for 1 % and 2 % biconvex sections and extrapolated linearly to
// t = 0: v₀ = 2·v(1 %) − v(2 %). The flat-plate theory (β = √3, pivot
// x₀ = h·c, rates per q·c/V∞):
//   Cmα = −(4/β)(½ − h),  Cmq = −(4/β)(⅓ − h + h²),  Cmα̇ = (4/β³)(⅓ − h/2).
#include <gmock/gmock.h>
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

const double kBeta = std::sqrt(3.0);

double TheoryCmAlpha(double h) { return -(4 / kBeta) * (0.5 - h); }
double TheoryCmQ(double h) { return -(4 / kBeta) * (1.0 / 3 - h + h * h); }
double TheoryCmAlphaDot(double h) {
  return (4 / (kBeta * kBeta * kBeta)) * (1.0 / 3 - h / 2);
}

// Derivatives by name from the integral method (the rotary pair has its
// own method).
using Derivatives = std::map<std::string, double>;

Derivatives RunSection(const std::string& motion, double thickness,
                       double pivot, double* frequency = nullptr) {
  const std::string json = absl::StrFormat(
      R"({"name": "thin section",
          "geometry": {"section": {"shape": "BICONVEX",
                       "thickness_ratio": %g, "chord": 1}},
          "grid": {"axial": 96, "normal": 48, "wall_spacing": 0.004},
          "flow": {"mach": 2},
          "reference": {"moment_center": {"x": %g}},
          "motion": %s,
          "numerics": {"steps_per_cycle": 32, "cfl": 20,
                       "max_inner_iterations": 100, "inner_residual_drop": 3,
                       "steady_residual_drop": 8,
                       "steady_max_iterations": 4000, "time_step": 0.5},
          "identification": {"min_cycles": 2, "max_cycles": 3,
                             "methods": ["%s"]}})",
      thickness, pivot, motion,
      motion.find("free") != std::string::npos ? "fit" : "integral");
  auto result = test::RunCaseJson(json);
  EXPECT_TRUE(result.ok()) << result.status();
  Derivatives d;
  if (!result.ok()) return d;
  for (const auto& x : result->identification.derivatives) d[x.name] = x.value;
  if (frequency) *frequency = result->identification.frequency;
  return d;
}

std::string Pitch(double k = 0.1) {
  return absl::StrFormat(
      R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": %.17g}})", k);
}
const char kPlunge[] =
    R"({"plunge": {"amplitude_deg": 1, "reduced_frequency": 0.1}})";
const char kFlap[] =
    R"({"flap": {"amplitude_deg": 1, "reduced_frequency": 0.1}})";

double ToZeroThickness(double thin, double thick) { return 2 * thin - thick; }

void ExpectWithin(double value, double reference, double tolerance,
                  const std::string& what) {
  EXPECT_NEAR(value, reference, tolerance * std::abs(reference))
      << what << ": " << value << " against " << reference;
  std::printf("%s: %.6f against %.6f (%+.2f%%)\n", what.c_str(), value,
              reference, 100 * (value / reference - 1));
  ::testing::Test::RecordProperty(
      what, absl::StrFormat("%.6f (theory %.6f, %.2f%%)", value, reference,
                            100 * (value / reference - 1)));
}

TEST(ThinSectionTheoryTest, PitchAboutQuarterChord) {
  const Derivatives thin = RunSection(Pitch(), 0.01, 0.25);
  const Derivatives thick = RunSection(Pitch(), 0.02, 0.25);
  ExpectWithin(ToZeroThickness(thin.at("Cm_alpha"), thick.at("Cm_alpha")),
               TheoryCmAlpha(0.25), 0.03, "Cm_alpha h=0.25");
  ExpectWithin(ToZeroThickness(thin.at("Cm_q_plus_alphadot"),
                               thick.at("Cm_q_plus_alphadot")),
               TheoryCmQ(0.25) + TheoryCmAlphaDot(0.25), 0.05,
               "Cm_q_plus_alphadot h=0.25");
  ExpectWithin(ToZeroThickness(thin.at("CN_alpha"), thick.at("CN_alpha")),
               4 / kBeta, 0.03, "CN_alpha");
}

TEST(ThinSectionTheoryTest, PitchAboutMidChord) {
  const Derivatives thin = RunSection(Pitch(), 0.01, 0.5);
  const Derivatives thick = RunSection(Pitch(), 0.02, 0.5);
  // Theory: no static moment about mid-chord; judged against the lever
  // arm's scale (4/β)·¼ since 3 % of zero is no tolerance.
  EXPECT_NEAR(ToZeroThickness(thin.at("Cm_alpha"), thick.at("Cm_alpha")), 0.0,
              0.03 * std::abs(TheoryCmAlpha(0.25)));
  ExpectWithin(ToZeroThickness(thin.at("Cm_q_plus_alphadot"),
                               thick.at("Cm_q_plus_alphadot")),
               TheoryCmQ(0.5) + TheoryCmAlphaDot(0.5), 0.05,
               "Cm_q_plus_alphadot h=0.5");
}

TEST(ThinSectionTheoryTest, PlungeFlapRotaryAndSuperposition) {
  const Derivatives plunge_thin = RunSection(kPlunge, 0.01, 0.25);
  const Derivatives plunge = RunSection(kPlunge, 0.02, 0.25);
  const Derivatives flap_thin = RunSection(kFlap, 0.01, 0.25);
  const Derivatives flap = RunSection(kFlap, 0.02, 0.25);
  ExpectWithin(
      ToZeroThickness(plunge_thin.at("Cm_alphadot"), plunge.at("Cm_alphadot")),
      TheoryCmAlphaDot(0.25), 0.10, "Cm_alphadot (plunge)");
  ExpectWithin(ToZeroThickness(flap_thin.at("Cm_q"), flap.at("Cm_q")),
               TheoryCmQ(0.25), 0.10, "Cm_q (flap)");
  // The paper's check: Cmq from flapping plus Cmα̇ from plunging is the
  // pitching combination, on the same section.
  const Derivatives pitch = RunSection(Pitch(), 0.02, 0.25);
  ExpectWithin(flap.at("Cm_q") + plunge.at("Cm_alphadot"),
               pitch.at("Cm_q_plus_alphadot"), 0.02, "superposition");
  // Quasi-steady rotary (±q on the frozen section) against flapping.
  const Derivatives rotary =
      RunSection(R"({"rotary": {"pitch_rate": 0.005}})", 0.02, 0.25);
  ExpectWithin(rotary.at("Cm_q"), flap.at("Cm_q"), 0.05, "rotary vs flap");
}

TEST(ThinSectionTheoryTest, FreeVibrationAgreesWithForcedPitch) {
  // I* such that the free frequency is about k = 0.1: ν² ≈ −Cmα/I*. The
  // structure is integrated by BDF2, whose frequency error grows like
  // (ν·Δt)²: Δt = 0.5 (ν·Δt = 0.05) keeps it well under the 1 % asked of
  // Cmα ∝ ν² (at Δt = 1.5 the free Cmα came out 1.4 % low).
  double nu = 0.0;
  const Derivatives free = RunSection(
      R"({"free": {"initial_deg": 1, "inertia": 55, "damping": 0,
                   "duration": 160}})",
      0.02, 0.25, &nu);
  ASSERT_GT(nu, 0.05);
  std::printf("free frequency nu = %.6f\n", nu);
  const Derivatives forced = RunSection(Pitch(nu), 0.02, 0.25);
  ExpectWithin(free.at("Cm_alpha"), forced.at("Cm_alpha"), 0.01,
               "free vs forced Cm_alpha");
  ExpectWithin(free.at("Cm_q_plus_alphadot"), forced.at("Cm_q_plus_alphadot"),
               0.05, "free vs forced Cm_q_plus_alphadot");
}

}  // namespace
}  // namespace dynderiv::run
