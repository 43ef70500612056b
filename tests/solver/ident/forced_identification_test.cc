// Verification rung 1 (forced): identification recovers known derivatives
// from synthetic histories of Etkin's linear model.
#include "solver/ident/forced_identification.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/spec/run_plan.h"
#include "tests/support/synthetic_history.h"

namespace dynderiv::ident {
namespace {

using testing::ForcedSignal;
using ::testing::HasSubstr;
using testing::MakeForcedHistory;

const char* const kMethods[] = {"integral", "fft", "czt", "phase",
                                "regression"};

struct Truth {
  std::string name;
  double value;
};

// The derivatives the signal was built with, under the names the motion
// identifies.
std::vector<Truth> Expected(const ForcedSignal& s) {
  switch (s.motion) {
    case ForcedMotion::kPitch:
      return {{"Cm_alpha", s.cm_static},
              {"Cm_q_plus_alphadot", s.cm_rate},
              {"CN_alpha", s.cn_static},
              {"CN_q_plus_alphadot", s.cn_rate}};
    case ForcedMotion::kPlunge:
      return {{"Cm_alpha", s.cm_static},
              {"Cm_alphadot", s.cm_rate},
              {"CN_alpha", s.cn_static},
              {"CN_alphadot", s.cn_rate}};
    case ForcedMotion::kFlap:
      return {{"Cm_q", s.cm_rate}, {"CN_q", s.cn_rate}};
  }
  return {};
}

const IdentifiedDerivative* Find(const IdentificationResult& r,
                                 const std::string& name,
                                 const std::string& method) {
  return testing::FindDerivative(r, name, method);
}

struct Case {
  ForcedMotion motion;
  bool estimate_k;
  double jitter;
};

class NoiseFreeTest : public ::testing::TestWithParam<Case> {};

// Exact signals: every method recovers every derivative to 1e-6 relative,
// on uniform and on jittered (non-uniform) sampling, with k given or
// estimated from the motion channel.
TEST_P(NoiseFreeTest, EveryMethodIsExact) {
  ForcedSignal s;
  s.motion = GetParam().motion;
  s.jitter = GetParam().jitter;
  s.samples_per_cycle = 73;  // non-integer samples per window quarter
  const TimeHistory h = MakeForcedHistory(s);
  ForcedOptions o = spec::DefaultForcedOptions();
  o.motion = s.motion;
  if (!GetParam().estimate_k) o.reduced_frequency = s.k;
  auto r = IdentifyForced(h, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_NEAR(r->frequency, s.k, 1e-9 * s.k);
  EXPECT_EQ(r->cycles_used, s.cycles);
  EXPECT_NEAR(r->amplitude_deg, s.amplitude_deg, 1e-9);
  for (const Truth& t : Expected(s)) {
    for (const char* m : kMethods) {
      const IdentifiedDerivative* d = Find(*r, t.name, m);
      ASSERT_NE(d, nullptr) << t.name << " " << m;
      EXPECT_NEAR(d->value, t.value, 1e-6 * std::abs(t.value))
          << t.name << " by " << m;
    }
  }
  EXPECT_TRUE(r->warnings.empty()) << r->warnings.front();
}

INSTANTIATE_TEST_SUITE_P(
    Motions, NoiseFreeTest,
    ::testing::Values(Case{ForcedMotion::kPitch, false, 0.0},
                      Case{ForcedMotion::kPitch, true, 0.0},
                      Case{ForcedMotion::kPitch, true, 0.6},
                      Case{ForcedMotion::kPlunge, false, 0.6},
                      Case{ForcedMotion::kPlunge, true, 0.0},
                      Case{ForcedMotion::kFlap, false, 0.0},
                      Case{ForcedMotion::kFlap, true, 0.6}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(ForcedMotionName(info.param.motion)) +
             (info.param.estimate_k ? "_estimated_k" : "_given_k") +
             (info.param.jitter > 0 ? "_nonuniform" : "_uniform");
    });

class NoisyTest : public ::testing::TestWithParam<ForcedMotion> {};

// 1 % Gaussian noise, a start-up transient and a 10 % second harmonic:
// regression and FFT within 1 % with standard errors that cover the truth
// (3σ), the transient cycles dropped, the harmonic flagged.
TEST_P(NoisyTest, RobustToNoiseTransientAndHarmonic) {
  ForcedSignal s;
  s.motion = GetParam();
  s.cycles = 8;
  s.noise = 0.01;
  s.second_harmonic = 0.10;
  s.transient = 0.5;
  s.transient_cycles = 0.4;
  s.jitter = 0.3;
  const TimeHistory h = MakeForcedHistory(s);
  ForcedOptions o = spec::DefaultForcedOptions();
  o.motion = s.motion;
  auto r = IdentifyForced(h, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_LT(r->cycles_used, s.cycles) << "the transient was not removed";
  EXPECT_GE(r->cycles_used, 4);
  EXPECT_NEAR(r->harmonic_ratio, 0.10, 0.01);
  bool harmonic_warned = false;
  for (const auto& w : r->warnings) {
    harmonic_warned =
        harmonic_warned || w.find("harmonics") != std::string::npos;
  }
  EXPECT_TRUE(harmonic_warned);
  for (const Truth& t : Expected(s)) {
    for (const char* m : kMethods) {
      const IdentifiedDerivative* d = Find(*r, t.name, m);
      ASSERT_NE(d, nullptr);
      const double error = std::abs(d->value - t.value);
      const bool strict =
          std::string(m) == "regression" || std::string(m) == "fft";
      EXPECT_LT(error, (strict ? 0.01 : 0.02) * std::abs(t.value))
          << t.name << " by " << m << " = " << d->value;
      EXPECT_GT(d->std_error, 0.0) << t.name << " by " << m;
      if (strict) {
        EXPECT_LT(error, 3.0 * d->std_error)
            << t.name << " by " << m << ": error " << error
            << " not covered by std_error " << d->std_error;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Motions, NoisyTest,
    ::testing::Values(ForcedMotion::kPitch, ForcedMotion::kPlunge,
                      ForcedMotion::kFlap),
    [](const ::testing::TestParamInfo<ForcedMotion>& info) {
      return std::string(ForcedMotionName(info.param));
    });

// The identification speaks per L/V only; the one conversion, where the
// values are shown, doubles the rate derivatives and leaves the static ones.
TEST(ForcedIdentificationTest, RatesComePerLOverVAndConvertOnceToLOver2V) {
  ForcedSignal s;
  const TimeHistory h = MakeForcedHistory(s);
  ForcedOptions o = spec::DefaultForcedOptions();
  o.methods = {"fft"};
  auto per_l_v = IdentifyForced(h, o);
  ASSERT_TRUE(per_l_v.ok()) << per_l_v.status();
  for (const auto& d : per_l_v->derivatives) {
    EXPECT_EQ(d.normalization, Normalization::kLOverV) << d.name;
  }
  IdentificationResult per_l_2v = *per_l_v;
  per_l_2v.derivatives =
      ToNormalization(per_l_v->derivatives, Normalization::kLOver2V);
  const auto* rate_1 = Find(*per_l_v, "Cm_q_plus_alphadot", "fft");
  const auto* rate_2 = Find(per_l_2v, "Cm_q_plus_alphadot", "fft");
  const auto* static_1 = Find(*per_l_v, "Cm_alpha", "fft");
  const auto* static_2 = Find(per_l_2v, "Cm_alpha", "fft");
  ASSERT_TRUE(rate_1 && rate_2 && static_1 && static_2);
  EXPECT_TRUE(rate_1->is_rate);
  EXPECT_FALSE(static_1->is_rate);
  EXPECT_NEAR(rate_2->value, 2.0 * rate_1->value, 1e-12);
  EXPECT_NEAR(rate_2->std_error, 2.0 * rate_1->std_error, 1e-15);
  EXPECT_EQ(rate_2->normalization, Normalization::kLOver2V);
  EXPECT_DOUBLE_EQ(static_2->value, static_1->value);
  // And back: the conversion is its own inverse's partner.
  const auto back =
      ToNormalization(per_l_2v.derivatives, Normalization::kLOverV);
  EXPECT_NEAR(back[0].value, per_l_v->derivatives[0].value, 1e-15);
}

TEST(ForcedIdentificationTest, MotionFromGivenParametersWithoutMotionColumn) {
  ForcedSignal s;
  TimeHistory full = MakeForcedHistory(s);
  const TimeHistory h(full.time(), {{"Cm", full.Channel("Cm")}});
  ForcedOptions o = spec::DefaultForcedOptions();
  o.reduced_frequency = s.k;
  o.amplitude_deg = s.amplitude_deg;
  o.mean_deg = s.mean_deg;
  auto r = IdentifyForced(h, o);
  ASSERT_TRUE(r.ok()) << r.status();
  const auto* d = Find(*r, "Cm_q_plus_alphadot", "regression");
  ASSERT_NE(d, nullptr);
  EXPECT_NEAR(d->value, s.cm_rate, 1e-6 * std::abs(s.cm_rate));
}

TEST(ForcedIdentificationTest, FixedTransientCyclesAreDiscarded) {
  ForcedSignal s;
  ForcedOptions o = spec::DefaultForcedOptions();
  o.transient_cycles = 2;
  auto r = IdentifyForced(MakeForcedHistory(s), o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->cycles_used, s.cycles - 2);
  o.transient_cycles = s.cycles;
  auto too_many = IdentifyForced(MakeForcedHistory(s), o);
  ASSERT_FALSE(too_many.ok());
  EXPECT_THAT(too_many.status().message(), HasSubstr("transient cycles"));
}

TEST(ForcedIdentificationTest, MethodSubsetKeepsRegistryOrder) {
  ForcedOptions o = spec::DefaultForcedOptions();
  o.methods = {"regression", "integral"};
  auto r = IdentifyForced(MakeForcedHistory(ForcedSignal{}), o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->derivatives.size(), 8u);  // 2 methods × 2 responses × 2
  EXPECT_EQ(r->derivatives.front().method, "integral");
  EXPECT_EQ(r->derivatives.back().method, "regression");
}

}  // namespace
}  // namespace dynderiv::ident
