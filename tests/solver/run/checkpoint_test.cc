// Checkpoints: an exact round trip, and every damaged file refused as
// DATA_LOSS naming the file (never a silently wrong restart).
#include "solver/run/checkpoint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/numerics/fnv1a.h"
#include "solver/spec/case_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

using ::testing::HasSubstr;

CheckpointState Sample() {
  CheckpointState s;
  s.spec_fingerprint = 0x1234abcd5678ef90u;
  s.cells = 42;
  s.step = 17;
  s.u = {1.0, -2.5, 1e-300, 3.14159};
  s.u_n = {0.5, 0.25};
  s.u_nm1 = {-0.0, 7.0};
  s.last_dt = 0.125;
  s.stepper_steps = 17;
  s.has_oscillator = true;
  s.oscillator.theta_n = 0.01;
  s.oscillator.moment_n = -0.002;
  s.oscillator.steps = 17;
  s.cycles_identified = 2;
  s.last_values = {-0.5, -0.17};
  s.converged = true;
  s.time = {0.0, 0.1};
  s.channel_names = {"Cm", "alpha_deg"};
  s.channels = {{0.1, 0.2}, {1.0, 2.0}};
  return s;
}

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(CheckpointTest, RoundTripIsExact) {
  const auto path = testing::Scratch("cp.bin");
  const CheckpointState s = Sample();
  ASSERT_TRUE(WriteCheckpoint(path.string(), s).ok());
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  auto r = ReadCheckpoint(path.string());
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->spec_fingerprint, s.spec_fingerprint);
  EXPECT_EQ(r->step, 17);
  EXPECT_EQ(r->u, s.u);
  EXPECT_TRUE(std::signbit(r->u_nm1[0]));
  EXPECT_EQ(r->oscillator.moment_n, s.oscillator.moment_n);
  EXPECT_EQ(r->last_values, s.last_values);
  EXPECT_TRUE(r->converged);
  EXPECT_EQ(r->channel_names, s.channel_names);
  EXPECT_EQ(r->channels, s.channels);
}

// The committed file of format version 1. A change of the format that
// keeps the version number fails here; a change with a new version needs a
// new golden file (regenerate: DYNDERIV_WRITE_GOLDEN=1 run_unit_test).
const std::filesystem::path kGolden =
    std::filesystem::path(DYNDERIV_SOURCE_DIR) /
    "tests/solver/run/golden/checkpoint_v1.bin";

TEST(CheckpointTest, GoldenFileOfThisVersion) {
  if (std::getenv("DYNDERIV_WRITE_GOLDEN") != nullptr) {
    ASSERT_TRUE(WriteCheckpoint(kGolden.string(), Sample()).ok());
  }
  const std::string golden = Slurp(kGolden);
  ASSERT_GT(golden.size(), 100u) << kGolden;
  const auto path = testing::Scratch("written.bin");
  ASSERT_TRUE(WriteCheckpoint(path.string(), Sample()).ok());
  EXPECT_EQ(Slurp(path), golden) << "the checkpoint format changed under "
                                    "the same version number";
  auto r = ReadCheckpoint(kGolden.string());
  ASSERT_TRUE(r.ok()) << r.status();
  const CheckpointState s = Sample();
  EXPECT_EQ(r->spec_fingerprint, s.spec_fingerprint);
  EXPECT_EQ(r->cells, s.cells);
  EXPECT_EQ(r->u, s.u);
  EXPECT_EQ(r->u_n, s.u_n);
  EXPECT_EQ(r->oscillator.theta_n, s.oscillator.theta_n);
  EXPECT_EQ(r->channels, s.channels);
}

TEST(CheckpointTest, AnotherVersionIsRefusedByName) {
  std::string bytes = Slurp(kGolden);
  ASSERT_GT(bytes.size(), 20u);
  // The version follows the 8-byte magic; the checksum (FNV-1a of all
  // that precedes it) closes the file: forge a sound version-2 file.
  const uint32_t version = 2;
  std::memcpy(bytes.data() + 8, &version, sizeof(version));
  const uint64_t sum = numerics::Fnv1a(bytes.data(), bytes.size() - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof(sum));
  const auto path = testing::Scratch("v2.bin");
  std::ofstream(path, std::ios::binary) << bytes;
  auto r = ReadCheckpoint(path.string());
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("format version 2, expected 1"));
}

TEST(CheckpointTest, DamagedFilesAreRefused) {
  const auto path = testing::Scratch("damaged.bin");
  ASSERT_TRUE(WriteCheckpoint(path.string(), Sample()).ok());
  const std::string good = Slurp(path);
  auto expect_loss = [&](const std::string& bytes, const char* why) {
    std::ofstream(path, std::ios::binary) << bytes;
    auto r = ReadCheckpoint(path.string());
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(absl::IsDataLoss(r.status())) << r.status();
    EXPECT_THAT(r.status().message(), HasSubstr(path.string()));
    EXPECT_THAT(r.status().message(), HasSubstr(why));
  };
  expect_loss(good.substr(0, good.size() / 2), "checksum");
  std::string flipped = good;
  flipped[good.size() / 3] ^= 0x10;
  expect_loss(flipped, "checksum");
  expect_loss("not a checkpoint at all", "not a dynderiv checkpoint");
  auto missing = ReadCheckpoint((path.string() + ".absent"));
  EXPECT_TRUE(absl::IsNotFound(missing.status()));
}

TEST(CheckpointTest, FingerprintIgnoresThreadsOnly) {
  auto a = spec::ParseCaseJson(R"({"name": "a", "flow": {"mach": 2},
      "geometry": {"sharp_cone": {"half_angle_deg": 10, "length": 1}},
      "numerics": {"threads": 1}})",
                               "a");
  ASSERT_TRUE(a.ok());
  v1::CaseSpec b = *a;
  b.mutable_numerics()->set_threads(8);
  ASSERT_NE(test::ResolvedFingerprint(*a), 0u);
  EXPECT_EQ(test::ResolvedFingerprint(*a), test::ResolvedFingerprint(b));
  b.mutable_flow()->set_mach(2.0000001);
  EXPECT_NE(test::ResolvedFingerprint(*a), test::ResolvedFingerprint(b));
}

}  // namespace
}  // namespace dynderiv::run
