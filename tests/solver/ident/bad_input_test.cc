// Bad input gets an error that names the problem — never a crash, a hang or
// a silently wrong number.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/ident/forced_identification.h"
#include "solver/ident/free_identification.h"
#include "solver/spec/run_plan.h"
#include "tests/support/synthetic_history.h"

namespace dynderiv::ident {
namespace {

using testing::ForcedSignal;
using ::testing::HasSubstr;
using testing::MakeForcedHistory;

absl::Status Forced(const TimeHistory& h,
                    ForcedOptions o = spec::DefaultForcedOptions()) {
  return IdentifyForced(h, o).status();
}

TimeHistory WithChannel(const TimeHistory& h, const std::string& name,
                        std::vector<double> values) {
  TimeHistory copy = h;
  copy.SetChannel(name, std::move(values));
  return copy;
}

TEST(BadInputTest, MissingResponseColumns) {
  const TimeHistory full = MakeForcedHistory(ForcedSignal{});
  const TimeHistory h(full.time(), {{"alpha_deg", full.Channel("alpha_deg")}});
  EXPECT_THAT(Forced(h).message(), HasSubstr("neither a 'Cm' nor a 'CN'"));
}

TEST(BadInputTest, MissingMotionColumnWithoutParameters) {
  const TimeHistory full = MakeForcedHistory(ForcedSignal{});
  const TimeHistory h(full.time(), {{"Cm", full.Channel("Cm")}});
  const absl::Status s = Forced(h);
  EXPECT_TRUE(absl::IsInvalidArgument(s));
  EXPECT_THAT(s.message(), HasSubstr("'alpha_deg'"));
  EXPECT_THAT(s.message(), HasSubstr("--k"));
}

TEST(BadInputTest, TooFewCycles) {
  ForcedSignal s;
  s.cycles = 1;
  const TimeHistory one = MakeForcedHistory(s);
  // Keep 60 % of the single cycle.
  std::vector<double> t(one.time().begin(), one.time().begin() + 60);
  std::map<std::string, std::vector<double>> ch;
  for (const auto& name : one.ChannelNames()) {
    ch[name] = {one.Channel(name).begin(), one.Channel(name).begin() + 60};
  }
  ForcedOptions o = spec::DefaultForcedOptions();
  o.reduced_frequency = s.k;
  const absl::Status status = Forced(TimeHistory(t, ch), o);
  EXPECT_THAT(status.message(), HasSubstr("forcing cycles"));
  EXPECT_THAT(status.message(), HasSubstr("at least 1 whole cycle"));
  // Without k the frequency cannot be estimated from under two cycles.
  EXPECT_THAT(Forced(TimeHistory(t, ch)).message(), HasSubstr("--k"));
}

TEST(BadInputTest, NonMonotonicTimeAndNan) {
  TimeHistory h = MakeForcedHistory(ForcedSignal{});
  std::vector<double> t = h.time();
  std::swap(t[10], t[11]);
  std::map<std::string, std::vector<double>> ch;
  for (const auto& name : h.ChannelNames()) ch[name] = h.Channel(name);
  EXPECT_THAT(Forced(TimeHistory(t, ch)).message(),
              HasSubstr("must increase strictly"));

  std::vector<double> cm = h.Channel("Cm");
  cm[5] = std::numeric_limits<double>::quiet_NaN();
  const absl::Status s = Forced(WithChannel(h, "Cm", cm));
  EXPECT_THAT(s.message(), HasSubstr("'Cm' sample 5"));
  EXPECT_THAT(s.message(), HasSubstr("not a finite number"));
}

TEST(BadInputTest, ConstantResponse) {
  const TimeHistory h = MakeForcedHistory(ForcedSignal{});
  const absl::Status s =
      Forced(WithChannel(h, "Cm", std::vector<double>(h.size(), 0.02)));
  EXPECT_THAT(s.message(), HasSubstr("column 'Cm' is constant"));
}

TEST(BadInputTest, ZeroAmplitude) {
  const TimeHistory h = MakeForcedHistory(ForcedSignal{});
  const absl::Status s =
      Forced(WithChannel(h, "alpha_deg", std::vector<double>(h.size(), 2.0)));
  EXPECT_THAT(s.message(), HasSubstr("amplitude is zero"));
  ForcedOptions o = spec::DefaultForcedOptions();
  o.amplitude_deg = 0.0;
  EXPECT_THAT(Forced(h, o).message(),
              HasSubstr("amplitude_deg must be in (0, 90] (got 0)"));
  o.amplitude_deg = std::nan("");
  EXPECT_TRUE(absl::IsInvalidArgument(Forced(h, o)));
}

TEST(BadInputTest, UnknownOrRepeatedMethod) {
  const TimeHistory h = MakeForcedHistory(ForcedSignal{});
  ForcedOptions o = spec::DefaultForcedOptions();
  o.methods = {"fft", "wavelet"};
  const absl::Status s = Forced(h, o);
  EXPECT_THAT(s.message(),
              HasSubstr("unknown identification method 'wavelet'"));
  EXPECT_THAT(s.message(), HasSubstr("integral, fft, czt, phase, regression"));
  o.methods = {"fft", "fft"};
  EXPECT_THAT(Forced(h, o).message(), HasSubstr("listed 2 times"));
  // A free-only method is unknown for forced motion and vice versa.
  o.methods = {"logdec"};
  EXPECT_FALSE(Forced(h, o).ok());
  FreeOptions f{10.0, 0.0, {"integral"}};
  EXPECT_THAT(IdentifyFree(testing::MakeFreeHistory({}), f).status().message(),
              HasSubstr("allowed: fit, logdec, regression"));
}

TEST(BadInputTest, TooFewSamplesPerCycle) {
  ForcedSignal s;
  s.samples_per_cycle = 5;
  s.cycles = 8;
  EXPECT_THAT(Forced(MakeForcedHistory(s)).message(),
              HasSubstr("at least 8 per cycle"));
}

TEST(BadInputTest, FreeParameters) {
  const TimeHistory h = testing::MakeFreeHistory({});
  FreeOptions o{0.0, 0.0, {}};
  EXPECT_THAT(IdentifyFree(h, o).status().message(),
              HasSubstr("inertia I* must be > 0 (got 0)"));
  o = {10.0, -1.0, {}};
  EXPECT_THAT(IdentifyFree(h, o).status().message(),
              HasSubstr("damping c* must be >= 0 (got -1)"));
  o = {10.0, 0.0, {}};
  const TimeHistory flat(h.time(),
                         {{"theta_deg", std::vector<double>(h.size(), 1.0)}});
  EXPECT_THAT(IdentifyFree(flat, o).status().message(),
              HasSubstr("is constant"));
  const TimeHistory none(h.time(), {{"Cm", h.Channel("Cm")}});
  EXPECT_THAT(IdentifyFree(none, o).status().message(),
              HasSubstr("'theta_deg'"));
}

}  // namespace
}  // namespace dynderiv::ident
