#include "solver/spec/case_defaults.h"

#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include "absl/strings/str_split.h"
#include "solver/spec/case_file.h"

namespace dynderiv::spec {
namespace {

v1::CaseSpec Parse(const std::string& json) {
  auto spec = ParseCaseJson(json, "test");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return spec.ok() ? *spec : v1::CaseSpec();
}

TEST(CaseDefaultsTest, LeftOutFieldsTakeTheTableAndExplicitOnesStay) {
  v1::CaseSpec s = Parse(R"({"geometry": {"section": {"shape": "DIAMOND",
      "thickness_ratio": 0.02, "chord": 1}}, "flow": {"mach": 2},
      "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.1}},
      "numerics": {"scheme": "roe", "entropy_fix": 0, "cfl_ramp_iterations": 0,
                   "cfl": 7}})");
  ApplyDefaults(&s);
  // Explicit zeros are values, not "use the default" (round 1 replaced
  // them by 0.1 and 50).
  EXPECT_EQ(s.numerics().entropy_fix(), 0.0);
  EXPECT_TRUE(s.numerics().has_entropy_fix());
  EXPECT_EQ(s.numerics().cfl_ramp_iterations(), 0u);
  EXPECT_EQ(s.numerics().cfl(), 7.0);
  // Left out: the table, by scope.
  EXPECT_EQ(s.numerics().limiter(), "van_albada");  // roe's
  EXPECT_EQ(s.grid().axial(), 128u);                // sections'
  EXPECT_EQ(s.grid().circumferential(), 0u);        // not for sections
  EXPECT_EQ(s.numerics().steps_per_cycle(), 60u);   // harmonic motions'
  EXPECT_EQ(s.numerics().checkpoint_interval(), 60u);
  EXPECT_EQ(s.numerics().time_step(), 0.0);  // free motion's only
  EXPECT_EQ(s.flow().gamma(), 1.4);
  EXPECT_EQ(s.flow().temperature_k(), 0.0);  // viscous models only
  EXPECT_EQ(s.identification().max_cycles(), 8u);
  // Idempotent.
  v1::CaseSpec again = s;
  ApplyDefaults(&again);
  EXPECT_EQ(again.SerializeAsString(), s.SerializeAsString());
}

TEST(CaseDefaultsTest, DerivedDefaults) {
  v1::CaseSpec s = Parse(R"({"geometry": {"section": {"shape": "DIAMOND",
      "thickness_ratio": 0.02, "chord": 1}}, "flow": {"mach": 2},
      "grid": {"half_body": true},
      "motion": {"free": {"initial_deg": 1, "inertia": 5, "duration": 40}},
      "identification": {"min_cycles": 12}})");
  ApplyDefaults(&s);
  EXPECT_DOUBLE_EQ(s.numerics().time_step(), 40.0 / 1000.0);
  EXPECT_EQ(s.numerics().checkpoint_interval(), 100u);
  EXPECT_EQ(s.numerics().steps_per_cycle(), 0u);
  EXPECT_EQ(s.numerics().limiter(), "minmod");      // nnd's, the default scheme
  EXPECT_FALSE(s.numerics().has_entropy_fix());     // roe only
  EXPECT_EQ(s.identification().max_cycles(), 12u);  // at least min_cycles
}

// A viscous section's algebraic grid is smoothed unless the case says how
// many sweeps (0 included); Euler sections and bodies keep theirs
// unsmoothed.
TEST(CaseDefaultsTest, ViscousSectionsAreSmoothed) {
  const std::string section = R"({"geometry": {"section": {"shape":
      "DIAMOND", "thickness_ratio": 0.03, "chord": 1}}, "motion": {"steady":
      {}}, )";
  v1::CaseSpec laminar = Parse(
      section + R"("flow": {"mach": 2, "model": "LAMINAR", "reynolds": 2e4}})");
  ApplyDefaults(&laminar);
  EXPECT_EQ(laminar.grid().smoothing_iterations(), 50u);
  v1::CaseSpec rans = Parse(
      section + R"("flow": {"mach": 2, "model": "RANS_SA", "reynolds": 1e6}})");
  ApplyDefaults(&rans);
  EXPECT_EQ(rans.grid().smoothing_iterations(), 50u);
  v1::CaseSpec stated = Parse(section + R"("grid": {"smoothing_iterations": 0},
      "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 2e4}})");
  ApplyDefaults(&stated);
  EXPECT_TRUE(stated.grid().has_smoothing_iterations());
  EXPECT_EQ(stated.grid().smoothing_iterations(), 0u);
  v1::CaseSpec euler = Parse(section + R"("flow": {"mach": 2}})");
  ApplyDefaults(&euler);
  EXPECT_EQ(euler.grid().smoothing_iterations(), 0u);
  v1::CaseSpec body = Parse(R"({"geometry": {"sharp_cone": {"half_angle_deg":
      10, "length": 1}}, "motion": {"steady": {}}, "flow": {"mach": 2,
      "model": "LAMINAR", "reynolds": 2e4}})");
  ApplyDefaults(&body);
  EXPECT_EQ(body.grid().smoothing_iterations(), 0u);
}

TEST(CaseDefaultsTest, EveryRowNamesARealFieldAndReadsInItsText) {
  ASSERT_GT(CaseDefaults().size(), 20u);
  for (const FieldDefault& d : CaseDefaults()) {
    // Every segment of the path is a field of the case spec's schema, the
    // last one a scalar: a misspelt row would otherwise never apply.
    const google::protobuf::Descriptor* m = v1::CaseSpec::descriptor();
    const google::protobuf::FieldDescriptor* f = nullptr;
    for (absl::string_view part : absl::StrSplit(d.path, '.')) {
      ASSERT_NE(m, nullptr) << d.path;
      f = m->FindFieldByName(std::string(part));
      ASSERT_NE(f, nullptr) << d.path << ": no field " << part;
      m = f->message_type();
    }
    EXPECT_EQ(m, nullptr) << d.path << " is a message, not a value";
    EXPECT_FALSE(DefaultText(d.path).empty()) << d.path;
  }
  EXPECT_EQ(DefaultText("numerics.cfl"), "20 or 5");
  EXPECT_EQ(DefaultText("grid.axial"),
            "64 or 128 or 96");  // body, section, plate
  EXPECT_EQ(DefaultText("numerics.scheme"),
            "\"roe\" or \"nnd\"");  // viscous or not
  EXPECT_EQ(DefaultText("flow.mach"), "");
  EXPECT_EQ(DefaultText("numerics.carbuncle_fix"), "true");  // a bool
  // A misspelt path would never apply: the empty spec gets every
  // always-scoped row.
  v1::CaseSpec empty;
  ApplyDefaults(&empty);
  EXPECT_EQ(empty.numerics().cfl(), 20.0);  // line_implicit
  EXPECT_EQ(empty.numerics().steady_residual_drop(), 6.0);
  EXPECT_EQ(empty.identification().harmonic_warning_ratio(), 0.05);
  EXPECT_EQ(empty.identification().normalization(), v1::L_OVER_V);
  EXPECT_EQ(empty.flow().model(), v1::FlowSpec::EULER);
}

// `dynderiv identify` (no case spec) takes its thresholds by path: each
// path it asks for has a row for every case, equal to what a case gets.
TEST(CaseDefaultsTest, DefaultNumberOfThePathsWithoutACase) {
  v1::CaseSpec empty;
  ApplyDefaults(&empty);
  EXPECT_EQ(DefaultNumber("identification.periodicity_tolerance"),
            empty.identification().periodicity_tolerance());
  EXPECT_EQ(DefaultNumber("identification.harmonic_warning_ratio"),
            empty.identification().harmonic_warning_ratio());
  EXPECT_GT(DefaultNumber("identification.periodicity_tolerance"), 0.0);
  EXPECT_EQ(DefaultNumber("grid.axial"), 0.0);  // scoped rows only
}

}  // namespace
}  // namespace dynderiv::spec
