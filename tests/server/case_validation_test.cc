#include "server/case_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "server/spec_hash.h"
#include "solver/status/field_violation.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

TEST(CaseValidationTest, IndexesTheConditionOfAValidCase) {
  auto validated = ValidateCase(test::DemoSpec(), CaseLimits{});
  ASSERT_TRUE(validated.ok()) << validated.status();
  const CaseIndex* index = &validated->index;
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
  v1::CaseSpec spec = test::DemoSpec();
  spec.set_name("");
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("name = 0 characters: 1..128 are allowed"));
  spec = test::DemoSpec();
  spec.add_tags(std::string(65, 'x'));
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("tags[3] = 65 characters"));
  spec = test::DemoSpec();
  spec.mutable_grid()->set_plot3d_file("/etc/passwd");
  EXPECT_THAT(ValidateCase(spec, {}).status().message(),
              HasSubstr("grid.plot3d_file = \"/etc/passwd\""));
  CaseLimits small;
  small.max_cells = 10000;
  auto cells = ValidateCase(test::DemoSpec(), small);
  EXPECT_EQ(cells.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(cells.status().message(), HasSubstr("20480 cells"));
  small = {};
  small.max_steps = 100;
  auto steps = ValidateCase(test::DemoSpec(), small);
  EXPECT_EQ(steps.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(steps.status().message(), HasSubstr("160 physical steps"));
  spec = test::DemoSpec();
  spec.mutable_motion()->mutable_pitch()->set_amplitude_deg(25);
  auto bad = ValidateCase(spec, {});
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(),
              HasSubstr("motion.pitch.amplitude_deg = 25"));
  // Every bad field, the labels' and the spec's together, as data.
  spec.set_name("");
  spec.mutable_flow()->set_mach(-2);
  spec.mutable_numerics()->set_cfl(-1);
  const auto violations = FieldViolationsOf(ValidateCase(spec, {}).status());
  ASSERT_EQ(violations.size(), 4u);
  EXPECT_EQ(violations[0].path, "name");
}

TEST(SpecHashTest, SamePhysicsSameHash) {
  auto hash = [](const v1::CaseSpec& spec) {
    auto v = ValidateCase(spec, {});
    EXPECT_TRUE(v.ok()) << v.status();
    return v.ok() ? CanonicalSpecHash(v->resolved.canonical_bytes)
                  : std::string();
  };
  const v1::CaseSpec spec = test::DemoSpec();
  v1::CaseSpec relabelled = spec;
  relabelled.set_name("another name");
  relabelled.clear_tags();
  relabelled.mutable_numerics()->set_threads(7);
  relabelled.mutable_numerics()->set_checkpoint_interval(3);
  // Defaults written out are the same case.
  relabelled.mutable_numerics()->set_max_inner_iterations(40);
  relabelled.mutable_flow()->set_gamma(1.4);
  relabelled.mutable_reference()->set_length(1.0);
  EXPECT_EQ(hash(spec), hash(relabelled));
  EXPECT_EQ(hash(spec).size(), 64u);
  v1::CaseSpec other = spec;
  other.mutable_flow()->set_mach(2.6);
  EXPECT_NE(hash(spec), hash(other));
  // SHA-256 of the empty string, for the bytes of an empty form.
  EXPECT_EQ(CanonicalSpecHash(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
}  // namespace dynderiv::server
