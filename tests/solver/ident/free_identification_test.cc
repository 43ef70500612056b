// Verification rung 1 (free): Cmα and Cmq + Cmα̇ from exact damped
// responses in each damping regime.
#include "solver/ident/free_identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/synthetic_history.h"

namespace dynderiv::ident {
namespace {

using testing::FreeSignal;
using testing::MakeFreeHistory;

struct Regime {
  std::string name;
  FreeSignal signal;
  std::vector<std::string> methods;  // those that must apply
};

// Small damping: ζ ≈ 0.08, ~6 cycles in the record. Large: two real roots
// (−0.5 and −1.5; separating exponentials grows ill-conditioned as their
// ratio grows, so with 1 % noise the 1 % claim is for ratios of this order).
// Critical: Cmα set to the critical value of the other parameters. The
// non-oscillating records need 40000 samples: at 4000 the best possible
// (maximum-likelihood) standard error is 1.5 %.
std::vector<Regime> Regimes() {
  Regime small{"oscillatory", FreeSignal{}, {"fit", "logdec", "regression"}};
  small.signal.duration = 120.0;
  small.signal.samples = 1200;

  Regime large{"overdamped", FreeSignal{}, {"fit", "regression"}};
  large.signal.inertia = 2.0;
  large.signal.damping = 1.0;
  large.signal.cm_alpha = -1.5;
  large.signal.cm_damping = -3.0;
  large.signal.duration = 15.0;
  large.signal.samples = 40000;

  Regime critical{"critical", FreeSignal{}, {"fit", "regression"}};
  critical.signal.inertia = 2.0;
  critical.signal.damping = 1.0;
  critical.signal.cm_damping = -1.0;
  critical.signal.cm_alpha = testing::CriticalCmAlpha(critical.signal);
  critical.signal.duration = 12.0;
  critical.signal.samples = 40000;
  return {small, large, critical};
}

const IdentifiedDerivative* Find(const IdentificationResult& r,
                                 const std::string& name,
                                 const std::string& method) {
  return testing::FindDerivative(r, name, method);
}

void ExpectRecovered(const Regime& regime, const IdentificationResult& r,
                     double tolerance, bool check_coverage) {
  const double truth_alpha = regime.signal.cm_alpha;
  const double truth_damp = regime.signal.cm_damping;
  for (const std::string& m : regime.methods) {
    const auto* a = Find(r, "Cm_alpha", m);
    const auto* d = Find(r, "Cm_q_plus_alphadot", m);
    ASSERT_NE(a, nullptr) << regime.name << " " << m;
    ASSERT_NE(d, nullptr) << regime.name << " " << m;
    EXPECT_NEAR(a->value, truth_alpha, tolerance * std::abs(truth_alpha))
        << regime.name << " Cm_alpha by " << m;
    EXPECT_NEAR(d->value, truth_damp, tolerance * std::abs(truth_damp))
        << regime.name << " Cm_q_plus_alphadot by " << m;
    if (check_coverage) {
      EXPECT_LT(std::abs(a->value - truth_alpha), 3.5 * a->std_error)
          << regime.name << " " << m;
      EXPECT_LT(std::abs(d->value - truth_damp), 3.5 * d->std_error)
          << regime.name << " " << m;
    }
  }
}

TEST(FreeIdentificationTest, NoiseFreeEveryRegimeToOneInTenToTheFifth) {
  for (const Regime& regime : Regimes()) {
    for (double jitter : {0.0, 0.5}) {
      FreeSignal s = regime.signal;
      s.jitter = jitter;
      FreeOptions o{s.inertia, s.damping, {}};
      auto r = IdentifyFree(MakeFreeHistory(s), o);
      ASSERT_TRUE(r.ok()) << regime.name << ": " << r.status();
      EXPECT_EQ(r->regime, regime.name);
      ExpectRecovered(regime, *r, 1e-5, false);
    }
  }
}

TEST(FreeIdentificationTest, OnePercentNoiseWithinOnePercent) {
  for (const Regime& regime : Regimes()) {
    FreeSignal s = regime.signal;
    s.noise = 0.01;
    FreeOptions o{s.inertia, s.damping, regime.methods};
    auto r = IdentifyFree(MakeFreeHistory(s), o);
    ASSERT_TRUE(r.ok()) << regime.name << ": " << r.status();
    ExpectRecovered(regime, *r, 0.01, true);
  }
}

TEST(FreeIdentificationTest, NonOscillatingResponseSkipsLogDecrement) {
  const Regime large = Regimes()[1];
  FreeOptions o{large.signal.inertia, large.signal.damping, {}};
  auto r = IdentifyFree(MakeFreeHistory(large.signal), o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Find(*r, "Cm_alpha", "logdec"), nullptr);
  ASSERT_FALSE(r->warnings.empty());
  EXPECT_NE(r->warnings.front().find("logdec skipped"), std::string::npos);

  o.methods = {"logdec"};
  auto only = IdentifyFree(MakeFreeHistory(large.signal), o);
  ASSERT_FALSE(only.ok());
  EXPECT_NE(only.status().message().find("overdamped"), std::string::npos);
}

TEST(FreeIdentificationTest, OscillatoryFrequencyIsTheDampedOne) {
  const FreeSignal s = Regimes()[0].signal;
  FreeOptions o{s.inertia, s.damping, {}};
  auto r = IdentifyFree(MakeFreeHistory(s), o);
  ASSERT_TRUE(r.ok());
  const double a1 = (s.cm_damping - s.damping) / s.inertia;
  const double nu = 0.5 * std::sqrt(-(a1 * a1 + 4 * s.cm_alpha / s.inertia));
  EXPECT_NEAR(r->frequency, nu, 1e-8 * nu);
  EXPECT_GE(r->cycles_used, 5);
}

}  // namespace
}  // namespace dynderiv::ident
