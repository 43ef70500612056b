// End to end: `dynderiv identify` on CSV files, as a user runs it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/synthetic_history.h"

namespace dynderiv {
namespace {

using ::testing::HasSubstr;

using testing::CliRun;
using testing::Scratch;

CliRun RunCli(const std::string& args) {
  return testing::RunCli(DYNDERIV_CLI, args);
}

std::string WriteCsv(const ident::TimeHistory& h, const std::string& name,
                     const std::vector<std::string>& columns) {
  const auto path = Scratch(name);
  std::ofstream f(path);
  f << "# synthetic\nt";
  for (const auto& c : columns) f << "," << c;
  f << ",unused\n";
  f.precision(17);
  for (size_t i = 0; i < h.size(); ++i) {
    f << h.time()[i];
    for (const auto& c : columns) f << "," << h.Channel(c)[i];
    f << ",7\n";
  }
  return path.string();
}

TEST(IdentifyCliTest, PitchJsonHasTheDocumentedShapeAndValues) {
  testing::ForcedSignal s;
  const std::string csv = WriteCsv(testing::MakeForcedHistory(s), "pitch.csv",
                                   {"alpha_deg", "q", "CN", "Cm"});
  const CliRun r =
      RunCli("identify --history " + csv + " --motion pitch --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("derivatives"));
  EXPECT_NEAR(j["frequency"].get<double>(), s.k, 1e-9);
  EXPECT_EQ(j["cycles_used"].get<int>(), s.cycles);
  EXPECT_TRUE(j["warnings"].is_array());
  int seen = 0;
  for (const auto& d : j["derivatives"]) {
    for (const char* key :
         {"name", "method", "value", "std_error", "normalization"}) {
      ASSERT_TRUE(d.contains(key)) << key;
    }
    EXPECT_EQ(d["normalization"], "L/V");
    if (d["name"] == "Cm_q_plus_alphadot") {
      EXPECT_NEAR(d["value"].get<double>(), s.cm_rate,
                  1e-6 * std::abs(s.cm_rate))
          << d["method"];
      ++seen;
    }
  }
  EXPECT_EQ(seen, 5);  // one per forced method
}

TEST(IdentifyCliTest, TableAndNormalizationAndMethodSubset) {
  testing::ForcedSignal s;
  s.motion = ident::ForcedMotion::kPlunge;
  const std::string csv = WriteCsv(testing::MakeForcedHistory(s), "plunge.csv",
                                   {"alpha_deg", "Cm"});
  const CliRun table = RunCli("identify --history " + csv +
                              " --motion plunge --methods fft,phase");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("Cm_alphadot"));
  EXPECT_THAT(table.out, HasSubstr("phase"));
  EXPECT_THAT(table.out, ::testing::Not(HasSubstr("regression")));

  const CliRun j2 =
      RunCli("identify --history " + csv +
             " --motion plunge --methods fft --normalization L/2V "
             "--json");
  ASSERT_EQ(j2.exit_code, 0) << j2.err;
  const auto j = nlohmann::json::parse(j2.out);
  for (const auto& d : j["derivatives"]) {
    if (d["name"] == "Cm_alphadot") {
      EXPECT_NEAR(d["value"].get<double>(), 2 * s.cm_rate, 1e-5);
      EXPECT_EQ(d["normalization"], "L/2V");
    }
  }
}

TEST(IdentifyCliTest, FreeMotion) {
  testing::FreeSignal s;
  const std::string csv =
      WriteCsv(testing::MakeFreeHistory(s), "free.csv", {"theta_deg"});
  const CliRun r = RunCli("identify --history " + csv +
                          " --motion free --inertia 20 --damping 0.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["regime"], "oscillatory");
  bool found = false;
  for (const auto& d : j["derivatives"]) {
    if (d["name"] == "Cm_alpha" && d["method"] == "fit") {
      EXPECT_NEAR(d["value"].get<double>(), s.cm_alpha, 1e-5);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(IdentifyCliTest, BadInputExitsTwoWithAClearMessage) {
  testing::ForcedSignal s;
  const std::string csv =
      WriteCsv(testing::MakeForcedHistory(s), "bad.csv", {"alpha_deg", "Cm"});
  struct Expectation {
    std::string args;
    std::string message;
  };
  const std::vector<Expectation> cases = {
      {"--motion pitch --methods integral,magic",
       "unknown identification method 'magic'"},
      {"--motion yaw", "--motion 'yaw' is not known"},
      {"--motion pitch --amplitude-deg 0",
       "amplitude_deg must be in (0, 90] (got 0)"},
      {"--motion pitch --normalization L/3V",
       "normalization 'L/3V' is not known"},
      {"--motion free", "needs --inertia"},
      {"--motion free --inertia 1 --damping 0 --k 0.2",
       "--k applies to forced"},
      {"--motion pitch --inertia 3", "--inertia applies to --motion free only"},
      {"--motion flap", "'theta_deg'"},
  };
  for (const auto& c : cases) {
    const CliRun r = RunCli("identify --history " + csv + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  const CliRun missing =
      RunCli("identify --history /nonexistent.csv --motion pitch");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("cannot open history file"));
}

TEST(IdentifyCliTest, BundledDemoHistoriesIdentify) {
  const std::string dir = std::string(DYNDERIV_SOURCE_DIR) + "/cases/histories";
  const CliRun pitch = RunCli("identify --history " + dir +
                              "/flat_plate_m2_pitch.csv --motion pitch --json");
  ASSERT_EQ(pitch.exit_code, 0) << pitch.err;
  const CliRun free = RunCli("identify --history " + dir +
                             "/blunt_cone_free.csv --motion free --inertia 40 "
                             "--damping 0 --json");
  ASSERT_EQ(free.exit_code, 0) << free.err;
}

}  // namespace
}  // namespace dynderiv
