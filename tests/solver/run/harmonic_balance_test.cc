// Harmonic balance (numerics.time_method "harmonic_balance") against its
// two independent references: the same case marched in time by dual time
// stepping to its periodic state, and linearized supersonic theory for thin
// sections (DESIGN.md rung 5, as thin_section_theory_test.cc).
//
// The dual-time reference is Richardson-extrapolated from 32 and 64 steps
// a cycle (BDF2 is second order: measured on the 2 % biconvex in pitch at
// Mach 2, 32/64/128 steps gave Cm_q + Cm_α̇ = −0.15759, −0.15891, −0.15927,
// differences in the ratio 3.7), each with its first cycle discarded as the
// start-up transient and its inner iterations converged 5 orders, so that
// what is compared is the periodic state of both methods on one grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "absl/strings/str_format.h"
#include "solver/run/case_run.h"
#include "solver/run/checkpoint.h"
#include "solver/spec/case_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

using Derivatives = std::map<std::string, double>;

std::string Motion(const std::string& kind, double k) {
  return absl::StrFormat(
      R"({"%s": {"amplitude_deg": 1, "reduced_frequency": %.17g}})", kind, k);
}

// The grids: the verification grid of thin_section_theory_test.cc, and
// coarser ones for comparisons of two methods on one grid.
const char kFineGrid[] =
    R"({"axial": 96, "normal": 48, "wall_spacing": 0.004})";
const char kCoarseGrid[] =
    R"({"axial": 64, "normal": 36, "wall_spacing": 0.008, "growth_limit": 1.2})";
const char kTinyGrid[] =
    R"({"axial": 48, "normal": 28, "wall_spacing": 0.01, "growth_limit": 1.25})";

std::string SectionCase(const std::string& motion, double mach,
                        double thickness, const std::string& grid,
                        const std::string& numerics,
                        const std::string& identification) {
  return absl::StrFormat(
      R"({"name": "hb section",
          "geometry": {"section": {"shape": "BICONVEX",
                       "thickness_ratio": %g, "chord": 1}},
          "grid": %s,
          "flow": {"mach": %g},
          "reference": {"moment_center": {"x": 0.25}},
          "motion": %s, "numerics": %s, "identification": %s})",
      thickness, grid, mach, motion, numerics, identification);
}

Derivatives Values(const std::vector<ident::IdentifiedDerivative>& list) {
  Derivatives d;
  for (const auto& x : list) d[x.name] = x.value;
  return d;
}

Derivatives DualTime(const std::string& motion, double mach, int steps) {
  auto r = test::RunCaseJson(SectionCase(
      motion, mach, 0.02, kCoarseGrid,
      absl::StrFormat(R"({"steps_per_cycle": %d, "inner_residual_drop": 5,
                          "max_inner_iterations": 200})",
                      steps),
      R"({"methods": ["integral"], "transient_cycles": 1,
          "min_cycles": 1, "max_cycles": 2})"));
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok()) return {};
  EXPECT_EQ(r->unconverged_solves, 0);
  return Values(r->identification.derivatives);
}

// The solves of a harmonic-balance run with `harmonics` (N − 1, then N).
std::vector<HarmonicBalanceSolve> HarmonicBalance(
    const std::string& motion, double mach, int harmonics,
    double thickness = 0.02, const char* grid = kCoarseGrid,
    double oversampling = 1.0) {
  auto r = test::RunCaseJson(SectionCase(
      motion, mach, thickness, grid,
      absl::StrFormat(R"({"time_method": "harmonic_balance", "harmonics": %d,
                          "harmonic_oversampling": %g})",
                      harmonics, oversampling),
      R"({"methods": ["integral"]})"));
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok()) return {};
  EXPECT_TRUE(r->converged);
  EXPECT_EQ(r->unconverged_solves, 0);
  for (const HarmonicBalanceSolve& s : r->harmonic_balance) {
    EXPECT_TRUE(s.converged) << "N = " << s.harmonics;
  }
  return r->harmonic_balance;
}

void ExpectAgreement(const Derivatives& hb, const Derivatives& reference,
                     double tolerance, const std::string& what) {
  ASSERT_FALSE(reference.empty());
  ASSERT_EQ(hb.size(), reference.size()) << what;
  for (const auto& [name, value] : reference) {
    ASSERT_TRUE(hb.count(name)) << what << ": " << name;
    const double v = hb.at(name);
    std::printf("%s %s: %.6f against %.6f (%+.3f%%)\n", what.c_str(),
                name.c_str(), v, value, 100 * (v / value - 1));
    EXPECT_NEAR(v, value, tolerance * std::abs(value)) << what << " " << name;
  }
}

// N = 1, 2 and 3 against the periodic state of dual time, every derivative
// within 1 %; N = 1 also oversampled (twice the instants, the residual
// projected: the dealiased harmonic balance).
void CompareWithDualTime(const std::string& kind, double mach) {
  const std::string motion = Motion(kind, 0.1);
  const Derivatives coarse = DualTime(motion, mach, 32);
  const Derivatives fine = DualTime(motion, mach, 64);
  Derivatives reference;
  for (const auto& [name, v] : fine) {
    reference[name] = v + (v - coarse.at(name)) / 3.0;
  }
  const auto two = HarmonicBalance(motion, mach, 2);
  const auto three = HarmonicBalance(motion, mach, 3);
  ASSERT_EQ(two.size(), 2u);
  ASSERT_EQ(three.size(), 2u);
  const std::string what = absl::StrFormat("%s M%g", kind, mach);
  ExpectAgreement(Values(two[0].derivatives), reference, 0.01, what + " N=1");
  ExpectAgreement(Values(two[1].derivatives), reference, 0.01, what + " N=2");
  ExpectAgreement(Values(three[1].derivatives), reference, 0.01, what + " N=3");
  const auto dealiased =
      HarmonicBalance(motion, mach, 1, 0.02, kCoarseGrid, 2.0);
  ASSERT_EQ(dealiased.size(), 1u);
  ExpectAgreement(Values(dealiased[0].derivatives), reference, 0.01,
                  what + " N=1 oversampled 2");
  // The N = 2 solve that starts N = 3 is the N = 2 run's.
  ExpectAgreement(Values(three[0].derivatives), Values(two[1].derivatives),
                  1e-4, what + " N=2 twice");
}

TEST(HarmonicBalanceTest, PitchAgreesWithDualTimeAtMach2) {
  CompareWithDualTime("pitch", 2.0);
}
TEST(HarmonicBalanceTest, PitchAgreesWithDualTimeAtMach3) {
  CompareWithDualTime("pitch", 3.0);
}
TEST(HarmonicBalanceTest, PlungeAgreesWithDualTimeAtMach2) {
  CompareWithDualTime("plunge", 2.0);
}
TEST(HarmonicBalanceTest, PlungeAgreesWithDualTimeAtMach3) {
  CompareWithDualTime("plunge", 3.0);
}
TEST(HarmonicBalanceTest, FlapAgreesWithDualTimeAtMach2) {
  CompareWithDualTime("flap", 2.0);
}
TEST(HarmonicBalanceTest, FlapAgreesWithDualTimeAtMach3) {
  CompareWithDualTime("flap", 3.0);
}

// Linear theory through the zero-thickness extrapolation of the 1 % and
// 2 % sections, at thin_section_theory_test.cc's tolerances for pitch.
TEST(HarmonicBalanceTest, PitchAgreesWithLinearTheory) {
  const double beta = std::sqrt(3.0), h = 0.25;
  const std::string motion = Motion("pitch", 0.1);
  const Derivatives thin = Values(
      HarmonicBalance(motion, 2.0, 1, 0.01, kFineGrid).back().derivatives);
  const Derivatives thick = Values(
      HarmonicBalance(motion, 2.0, 1, 0.02, kFineGrid).back().derivatives);
  auto zero = [&](const char* name) {
    return 2 * thin.at(name) - thick.at(name);
  };
  const double cm_alpha = -(4 / beta) * (0.5 - h);
  const double damping = -(4 / beta) * (1.0 / 3 - h + h * h) +
                         (4 / (beta * beta * beta)) * (1.0 / 3 - h / 2);
  const double cn_damping = (4 / beta) * (0.5 - h) - 2 / (beta * beta * beta);
  EXPECT_NEAR(zero("Cm_alpha"), cm_alpha, 0.01 * std::abs(cm_alpha));
  EXPECT_NEAR(zero("Cm_q_plus_alphadot"), damping, 0.05 * std::abs(damping));
  EXPECT_NEAR(zero("CN_alpha"), 4 / beta, 0.01 * 4 / beta);
  EXPECT_NEAR(zero("CN_q_plus_alphadot"), cn_damping,
              0.08 * std::abs(cn_damping));
  std::printf(
      "theory: Cm_alpha %.5f (%.5f), damping %.5f (%.5f), CN_alpha "
      "%.5f (%.5f), CN damping %.5f (%.5f)\n",
      zero("Cm_alpha"), cm_alpha, zero("Cm_q_plus_alphadot"), damping,
      zero("CN_alpha"), 4 / beta, zero("CN_q_plus_alphadot"), cn_damping);
}

// The ends of the reduced-frequency range converge on the defaults; at
// k = 0.01 the derivatives are the quasi-steady ones of k = 0.1 within the
// frequency's own effect (a few per cent of the damping).
TEST(HarmonicBalanceTest, ReducedFrequenciesFrom001To1Converge) {
  const auto slow = HarmonicBalance(Motion("pitch", 0.01), 2.0, 1);
  const auto fast = HarmonicBalance(Motion("pitch", 1.0), 2.0, 3);
  ASSERT_FALSE(slow.empty());
  ASSERT_FALSE(fast.empty());
  const Derivatives quasi_steady = Values(slow.back().derivatives);
  const Derivatives reference =
      Values(HarmonicBalance(Motion("pitch", 0.1), 2.0, 1).back().derivatives);
  EXPECT_NEAR(quasi_steady.at("Cm_alpha"), reference.at("Cm_alpha"),
              0.005 * std::abs(reference.at("Cm_alpha")));
  EXPECT_NEAR(quasi_steady.at("Cm_q_plus_alphadot"),
              reference.at("Cm_q_plus_alphadot"),
              0.03 * std::abs(reference.at("Cm_q_plus_alphadot")));
  // At k = 1 the response is no longer quasi-steady: the static part falls
  // (Cmα −0.459 against −0.538 at k = 0.1 on the 96 × 48 grid).
  const Derivatives high = Values(fast.back().derivatives);
  EXPECT_LT(std::abs(high.at("Cm_alpha")),
            0.95 * std::abs(reference.at("Cm_alpha")));
}

// A run stopped after its N − 1 solve continues from that solve's
// checkpoint to the same bits; a checkpoint of another case is refused.
TEST(HarmonicBalanceTest, ResumesFromTheCheckpointBitForBit) {
  auto spec = spec::ParseCaseJson(
      SectionCase(Motion("pitch", 0.2), 2.0, 0.02, kTinyGrid,
                  R"({"time_method": "harmonic_balance", "harmonics": 2})",
                  R"({"methods": ["integral"]})"),
      "resume");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto setup = test::ResolvedFlow(*spec);
  auto plan = test::ResolvedPlan(*spec);
  ASSERT_TRUE(setup.ok() && plan.ok());
  const auto path = testing::Scratch("hb_checkpoint.bin");
  std::filesystem::remove(path);
  RunControls controls;
  controls.checkpoint_path = path.string();
  controls.spec_fingerprint = test::ResolvedFingerprint(*spec);
  auto whole = RunCase(*setup, *plan, controls);
  ASSERT_TRUE(whole.ok()) << whole.status();
  EXPECT_EQ(whole->checkpoint_step, 1);
  auto cp = ReadCheckpoint(path.string());
  ASSERT_TRUE(cp.ok()) << cp.status();
  EXPECT_EQ(cp->step, 1);
  controls.resume = true;
  auto resumed = RunCase(*setup, *plan, controls);
  ASSERT_TRUE(resumed.ok()) << resumed.status();
  ASSERT_EQ(resumed->identification.derivatives.size(),
            whole->identification.derivatives.size());
  for (size_t i = 0; i < whole->identification.derivatives.size(); ++i) {
    const auto& a = whole->identification.derivatives[i];
    const auto& b = resumed->identification.derivatives[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.value, b.value) << a.name;
  }
  ASSERT_EQ(resumed->harmonic_balance.size(), 2u);
  EXPECT_EQ(resumed->harmonic_balance[0].iterations,
            whole->harmonic_balance[0].iterations);
  EXPECT_EQ(resumed->harmonic_balance[1].iterations,
            whole->harmonic_balance[1].iterations);

  spec->mutable_flow()->set_mach(2.2);
  auto other_setup = test::ResolvedFlow(*spec);
  auto other_plan = test::ResolvedPlan(*spec);
  ASSERT_TRUE(other_setup.ok() && other_plan.ok());
  controls.spec_fingerprint = test::ResolvedFingerprint(*spec);
  auto refused = RunCase(*other_setup, *other_plan, controls);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("belongs to another case"),
            std::string::npos)
      << refused.status();
}

}  // namespace
}  // namespace dynderiv::run
