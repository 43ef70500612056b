#include "server/case_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "server/spec_hash.h"
#include "solver/run/case_file.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

v1::CaseSpec Demo() {
  auto spec = run::ReadCaseFile(DYNDERIV_SOURCE_DIR "/cases/demo.json");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return *spec;
}

TEST(CaseValidationTest, IndexesTheConditionOfAValidCase) {
  auto index = ValidateCase(Demo(), CaseLimits{});
  ASSERT_TRUE(index.ok()) << index.status();
  EXPECT_EQ(index->family, v1::OGIVE_CYLINDER);
  EXPECT_EQ(index->motion, "pitch");
  EXPECT_DOUBLE_EQ(index->mach, 2.5);
  EXPECT_DOUBLE_EQ(index->reduced_frequency, 0.1);
  EXPECT_DOUBLE_EQ(index->amplitude_deg, 1.0);
  // Moment centre 3 calibers behind the nose of a 5-caliber body.
  EXPECT_DOUBLE_EQ(index->cg_x_fraction, 0.6);
  EXPECT_EQ(index->grid_cells, 40 * 16 * 32);
  EXPECT_DOUBLE_EQ(
      index->geometry_parameters.at("ogive_cylinder.total_length_calibers"),
      5.0);
}

TEST(CaseValidationTest, RefusesBadLabelsFilesAndCasesPastTheLimits) {
  v1::CaseSpec spec = Demo();
  spec.set_name("");
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("name has 0 characters; 1..128"));
  spec = Demo();
  spec.add_tags(std::string(65, 'x'));
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("tags[3] has 65 characters"));
  spec = Demo();
  spec.mutable_grid()->set_plot3d_file("/etc/passwd");
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("grid.plot3d_file = \"/etc/passwd\""));
  CaseLimits small;
  small.max_cells = 10000;
  auto cells = ValidateCase(Demo(), small);
  EXPECT_EQ(cells.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(cells.status().message(), HasSubstr("20480 cells"));
  small = {};
  small.max_steps = 100;
  auto steps = ValidateCase(Demo(), small);
  EXPECT_EQ(steps.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(steps.status().message(), HasSubstr("160 physical steps"));
  spec = Demo();
  spec.mutable_motion()->mutable_pitch()->set_amplitude_deg(25);
  auto bad = ValidateCase(spec, {});
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(),
              HasSubstr("motion.pitch.amplitude_deg = 25"));
}

TEST(SpecHashTest, SamePhysicsSameHash) {
  const v1::CaseSpec spec = Demo();
  v1::CaseSpec relabelled = spec;
  relabelled.set_name("another name");
  relabelled.clear_tags();
  relabelled.mutable_numerics()->set_threads(7);
  relabelled.mutable_numerics()->set_checkpoint_interval(3);
  EXPECT_EQ(CanonicalSpecHash(spec), CanonicalSpecHash(relabelled));
  v1::CaseSpec other = spec;
  other.mutable_flow()->set_mach(2.6);
  EXPECT_NE(CanonicalSpecHash(spec), CanonicalSpecHash(other));
  // An empty spec (or one whose numerics only set threads) serializes to
  // no bytes: SHA-256 of the empty string.
  v1::CaseSpec threads_only;
  threads_only.mutable_numerics()->set_threads(4);
  EXPECT_EQ(CanonicalSpecHash(threads_only),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
}  // namespace dynderiv::server
