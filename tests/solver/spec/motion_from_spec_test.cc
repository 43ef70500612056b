#include "solver/spec/motion_from_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/status/field_violation.h"

namespace dynderiv::spec {
namespace {

using ::testing::HasSubstr;

TEST(MotionFromSpecTest, EveryBadFieldOfAHarmonicMotionIsNamed) {
  v1::MotionSpec spec;
  auto* m = spec.mutable_pitch();
  m->set_amplitude_deg(25);
  m->set_reduced_frequency(-1);
  m->set_mean_deg(40);
  m->set_ramp_fraction(1.5);
  auto motion = MotionFromSpec(spec, 0.0);
  ASSERT_FALSE(motion.ok());
  const auto v = FieldViolationsOf(motion.status());
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].path, "motion.pitch.mean_deg");
  EXPECT_EQ(v[0].value, "40");
  EXPECT_EQ(v[0].allowed, "must be in [-30, 30]");
  EXPECT_EQ(v[1].path, "motion.pitch.amplitude_deg");
  EXPECT_EQ(v[1].allowed, "must be in (0, 20]");
  EXPECT_EQ(v[2].path, "motion.pitch.reduced_frequency");
  EXPECT_EQ(v[3].path, "motion.pitch.ramp_fraction");
  EXPECT_THAT(motion.status().message(),
              HasSubstr("motion.pitch.amplitude_deg = 25: must be in (0, 20]"));
}

TEST(MotionFromSpecTest, RotaryRateAndNoMotion) {
  v1::MotionSpec rotary;
  rotary.mutable_rotary()->set_pitch_rate(0.5);
  const auto v = FieldViolationsOf(MotionFromSpec(rotary, 0.0).status());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "motion.rotary.pitch_rate");
  // No motion at all is a steady case.
  auto steady = MotionFromSpec(v1::MotionSpec(), 2.0);
  ASSERT_TRUE(steady.ok());
  EXPECT_NEAR((*steady)->At(0.0).alpha, 2.0 * M_PI / 180.0, 1e-15);
  v1::MotionSpec ok;
  ok.mutable_plunge()->set_amplitude_deg(1.0);
  ok.mutable_plunge()->set_reduced_frequency(0.1);
  EXPECT_TRUE(MotionFromSpec(ok, 0.0).ok());
}

}  // namespace
}  // namespace dynderiv::spec
