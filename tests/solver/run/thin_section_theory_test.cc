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
// t = 0: v₀ = 2·v(1 %) − v(2 %). The flat-plate theory (β = √(M² − 1),
// pivot x₀ = h·c, rates per q·c/V∞; Miles, "The Potential Theory of
// Unsteady Supersonic Flow", 1959, to first order in k):
//   Cmα = −(4/β)(½ − h),  Cmq = −(4/β)(⅓ − h + h²),  Cmα̇ = (4/β³)(⅓ − h/2),
//   CNα = 4/β,            CNq = (4/β)(½ − h),        CNα̇ = −2/β³.
// Each tolerance is about twice the error measured on 2026-12-16 (the
// development VM, 2 vCPUs; the figure is in the comment), rounded up to a
// half percent, or the physical bar where that is tighter.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

const double kBeta = std::sqrt(3.0);  // Mach 2

double TheoryCmAlpha(double h, double beta = kBeta) {
  return -(4 / beta) * (0.5 - h);
}
double TheoryCmQ(double h, double beta = kBeta) {
  return -(4 / beta) * (1.0 / 3 - h + h * h);
}
double TheoryCmAlphaDot(double h, double beta = kBeta) {
  return (4 / (beta * beta * beta)) * (1.0 / 3 - h / 2);
}
double TheoryCNq(double h, double beta = kBeta) {
  return (4 / beta) * (0.5 - h);
}
double TheoryCNAlphaDot(double beta = kBeta) {
  return -2 / (beta * beta * beta);
}

// Derivatives by name from the integral method (the rotary pair has its
// own method).
using Derivatives = std::map<std::string, double>;

// The inner iterations are line_implicit's, which the measured values in
// the comments came from: at these tight targets (8 orders steady, a cap of
// 100) they are also cheaper than the default's switch to Newton, which
// spends Newton iterations near the limiter's floor (the longest test took
// 1.5× as long with it, 2.8× on a loaded machine; docs/inner_solver.md).
absl::StatusOr<CaseResult> RunSectionCase(const std::string& motion,
                                          double thickness, double pivot,
                                          double mach = 2.0) {
  const std::string json = absl::StrFormat(
      R"({"name": "thin section",
          "geometry": {"section": {"shape": "BICONVEX",
                       "thickness_ratio": %g, "chord": 1}},
          "grid": {"axial": 96, "normal": 48, "wall_spacing": 0.004},
          "flow": {"mach": %g},
          "reference": {"moment_center": {"x": %g}},
          "motion": %s,
          "numerics": {"inner_solver": "line_implicit",
                       "steps_per_cycle": 32, "cfl": 20,
                       "max_inner_iterations": 100, "inner_residual_drop": 3,
                       "steady_residual_drop": 8,
                       "steady_max_iterations": 4000, "time_step": 0.5},
          "identification": {"min_cycles": 2, "max_cycles": 3,
                             "methods": ["%s"]}})",
      thickness, mach, pivot, motion,
      motion.find("free") != std::string::npos ? "fit" : "integral");
  return test::RunCaseJson(json);
}

Derivatives RunSection(const std::string& motion, double thickness,
                       double pivot, double* frequency = nullptr,
                       double mach = 2.0) {
  auto result = RunSectionCase(motion, thickness, pivot, mach);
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
  // Measured −0.47 %.
  ExpectWithin(ToZeroThickness(thin.at("Cm_alpha"), thick.at("Cm_alpha")),
               TheoryCmAlpha(0.25), 0.01, "Cm_alpha h=0.25");
  // Measured −3.6 %; the bar is the 5 % DESIGN.md asks of the damping.
  ExpectWithin(ToZeroThickness(thin.at("Cm_q_plus_alphadot"),
                               thick.at("Cm_q_plus_alphadot")),
               TheoryCmQ(0.25) + TheoryCmAlphaDot(0.25), 0.05,
               "Cm_q_plus_alphadot h=0.25");
  // Measured −0.35 %.
  ExpectWithin(ToZeroThickness(thin.at("CN_alpha"), thick.at("CN_alpha")),
               4 / kBeta, 0.01, "CN_alpha");
  // Measured −4.0 % (a difference of two terms, 0.58 and −0.38).
  ExpectWithin(ToZeroThickness(thin.at("CN_q_plus_alphadot"),
                               thick.at("CN_q_plus_alphadot")),
               TheoryCNq(0.25) + TheoryCNAlphaDot(), 0.08,
               "CN_q_plus_alphadot h=0.25");
}

// The same at Mach 3 (β = √8): the theory's 1/β and 1/β³ scalings, not
// one Mach number's numbers.
TEST(ThinSectionTheoryTest, PitchAboutQuarterChordAtMach3) {
  const double beta = std::sqrt(8.0);
  const Derivatives thin = RunSection(Pitch(), 0.01, 0.25, nullptr, 3.0);
  const Derivatives thick = RunSection(Pitch(), 0.02, 0.25, nullptr, 3.0);
  // Measured −0.11 %, +0.33 %, −0.08 %, +0.58 %.
  ExpectWithin(ToZeroThickness(thin.at("Cm_alpha"), thick.at("Cm_alpha")),
               TheoryCmAlpha(0.25, beta), 0.005, "M3 Cm_alpha h=0.25");
  ExpectWithin(ToZeroThickness(thin.at("Cm_q_plus_alphadot"),
                               thick.at("Cm_q_plus_alphadot")),
               TheoryCmQ(0.25, beta) + TheoryCmAlphaDot(0.25, beta), 0.01,
               "M3 Cm_q_plus_alphadot h=0.25");
  ExpectWithin(ToZeroThickness(thin.at("CN_alpha"), thick.at("CN_alpha")),
               4 / beta, 0.005, "M3 CN_alpha");
  ExpectWithin(ToZeroThickness(thin.at("CN_q_plus_alphadot"),
                               thick.at("CN_q_plus_alphadot")),
               TheoryCNq(0.25, beta) + TheoryCNAlphaDot(beta), 0.015,
               "M3 CN_q_plus_alphadot h=0.25");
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
  // Measured +3.2 %, −0.50 %, +1.69 %, −0.28 %.
  ExpectWithin(
      ToZeroThickness(plunge_thin.at("Cm_alphadot"), plunge.at("Cm_alphadot")),
      TheoryCmAlphaDot(0.25), 0.065, "Cm_alphadot (plunge)");
  ExpectWithin(ToZeroThickness(flap_thin.at("Cm_q"), flap.at("Cm_q")),
               TheoryCmQ(0.25), 0.01, "Cm_q (flap)");
  ExpectWithin(
      ToZeroThickness(plunge_thin.at("CN_alphadot"), plunge.at("CN_alphadot")),
      TheoryCNAlphaDot(), 0.035, "CN_alphadot (plunge)");
  ExpectWithin(ToZeroThickness(flap_thin.at("CN_q"), flap.at("CN_q")),
               TheoryCNq(0.25), 0.01, "CN_q (flap)");
  // The paper's check: Cmq from flapping plus Cmα̇ from plunging is the
  // pitching combination, on the same section.
  const Derivatives pitch = RunSection(Pitch(), 0.02, 0.25);
  // Measured +0.09 %.
  ExpectWithin(flap.at("Cm_q") + plunge.at("Cm_alphadot"),
               pitch.at("Cm_q_plus_alphadot"), 0.005, "superposition");
  // Quasi-steady rotary (±q on the frozen section) against flapping.
  const Derivatives rotary =
      RunSection(R"({"rotary": {"pitch_rate": 0.005}})", 0.02, 0.25);
  // Measured +0.02 %.
  ExpectWithin(rotary.at("Cm_q"), flap.at("Cm_q"), 0.005, "rotary vs flap");
}

// The peaks of |θ(t)| of a sampled response, each refined by the parabola
// through it and its neighbours: (t, |θ|) pairs, the release excluded.
std::vector<std::pair<double, double>> Peaks(const std::vector<double>& t,
                                             const std::vector<double>& theta) {
  std::vector<std::pair<double, double>> peaks;
  for (size_t n = 1; n + 1 < theta.size(); ++n) {
    const double a = std::abs(theta[n - 1]), b = std::abs(theta[n]),
                 c = std::abs(theta[n + 1]);
    if (!(b > a && b >= c)) continue;
    const double curvature = a - 2 * b + c;
    const double offset = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;
    peaks.emplace_back(t[n] + offset * (t[n + 1] - t[n]),
                       b - 0.25 * (a - c) * offset);
  }
  return peaks;
}

// Free vibration with structural damping c* > 0 against the single-degree-
// of-freedom model built from the forced-pitch derivatives at the free
// frequency: I*·θ'' + (c* − Cd)·θ' − Cmα·θ = 0, released from θ0 at rest,
// whose extrema have |θ| = θ0·e^{λt}, λ = (Cd − c*)/(2I*). The CFD
// envelope follows it within half a percent.
TEST(ThinSectionTheoryTest, DampedFreeVibrationFollowsTheForcedDerivatives) {
  // I* such that the free frequency is about k = 0.1: ν² ≈ −Cmα/I*. The
  // structure is integrated by BDF2, whose frequency error grows like
  // (ν·Δt)²: Δt = 0.5 (ν·Δt = 0.05) keeps it well under the 1 % asked of
  // Cmα ∝ ν² (at Δt = 1.5 the free Cmα came out 1.4 % low).
  const double inertia = 55.0, damping = 0.2, theta0_deg = 1.0;
  auto free = RunSectionCase(
      absl::StrFormat(R"({"free": {"initial_deg": %g, "inertia": %g,
                                   "damping": %g, "duration": 160}})",
                      theta0_deg, inertia, damping),
      0.02, 0.25);
  ASSERT_TRUE(free.ok()) << free.status();
  Derivatives free_values;
  for (const auto& x : free->identification.derivatives) {
    free_values[x.name] = x.value;
  }
  const double nu = free->identification.frequency;
  ASSERT_GT(nu, 0.05);
  std::printf("free frequency nu = %.6f\n", nu);
  const Derivatives forced = RunSection(Pitch(nu), 0.02, 0.25);
  // Measured −0.16 % and −0.75 %.
  ExpectWithin(free_values.at("Cm_alpha"), forced.at("Cm_alpha"), 0.005,
               "free vs forced Cm_alpha");
  ExpectWithin(free_values.at("Cm_q_plus_alphadot"),
               forced.at("Cm_q_plus_alphadot"), 0.015,
               "free vs forced Cm_q_plus_alphadot");

  const double lambda =
      (forced.at("Cm_q_plus_alphadot") - damping) / (2 * inertia);
  const auto peaks =
      Peaks(free->history.time(), free->history.Channel("theta_deg"));
  // 160 time units at ν ≈ 0.1: two and a half periods, five extrema.
  ASSERT_GE(peaks.size(), 4u);
  double worst = 0.0;
  for (const auto& [t, amplitude] : peaks) {
    const double sdf = theta0_deg * std::exp(lambda * t);
    worst = std::max(worst, std::abs(amplitude / sdf - 1));
  }
  std::printf(
      "envelope: %zu extrema, last %.4f deg at t* = %.1f, worst "
      "%.3f %% from the SDF model (lambda = %.5f)\n",
      peaks.size(), peaks.back().second, peaks.back().first, 100 * worst,
      lambda);
  // The issue's bar is 1 %; measured 0.14 % (2026-12-16).
  EXPECT_LT(worst, 0.005);
  // The damping shows: the last extremum is well below the release.
  EXPECT_LT(peaks.back().second, 0.8 * theta0_deg);
}

}  // namespace
}  // namespace dynderiv::run
