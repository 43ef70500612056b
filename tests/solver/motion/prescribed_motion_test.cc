// Prescribed motions: the kinematics against their own numerical
// derivatives (exactly analytic functions of time), the angle of attack
// against the relative wind computed here, and the spec validation.
#include "solver/motion/prescribed_motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace dynderiv::motion {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;

HarmonicParams Params(double ramp) {
  return {.mean = 2.0 * kDeg,
          .amplitude = 1.5 * kDeg,
          .reduced_frequency = 0.3,
          .ramp_fraction = ramp};
}

// Angle of the relative wind seen by the body: the freestream (1, 0, 0)
// minus the moment centre's velocity (0, 0, ż), plus the attitude θ.
double RelativeWindAlpha(const MotionState& s) {
  return s.theta + std::atan2(-s.z_rate, 1.0);
}

void ExpectConsistent(const PrescribedMotion& m, double t) {
  const double h = 1e-5;
  const MotionState s = m.At(t), a = m.At(t - h), b = m.At(t + h);
  EXPECT_NEAR(s.theta_rate, (b.theta - a.theta) / (2 * h), 1e-9);
  EXPECT_NEAR(s.theta_acceleration, (b.theta_rate - a.theta_rate) / (2 * h),
              1e-8);
  EXPECT_NEAR(s.z_rate, (b.z - a.z) / (2 * h), 1e-9);
  EXPECT_NEAR(s.z_acceleration, (b.z_rate - a.z_rate) / (2 * h), 1e-8);
  EXPECT_NEAR(s.alpha, RelativeWindAlpha(s), 1e-14);
  EXPECT_NEAR(s.alpha_rate, (b.alpha - a.alpha) / (2 * h), 1e-9);
  EXPECT_NEAR(s.q, s.theta_rate, 0.0);
  // A grid point follows the pose: velocity and acceleration by rigid-body
  // kinematics equal the derivatives of its position.
  const Eigen::Vector3d pivot0(0.7, 0.0, 0.1), x0(0.2, 0.3, -0.4);
  auto position = [&](const MotionState& st) {
    const flow::RigidPose p = PoseOf(st, pivot0);
    return Eigen::Vector3d(p.pivot + p.rotation * (x0 - pivot0));
  };
  const flow::RigidPose p = PoseOf(s, pivot0);
  const Eigen::Vector3d r = p.rotation * (x0 - pivot0);
  const Eigen::Vector3d v = p.velocity + p.angular_velocity.cross(r);
  const Eigen::Vector3d acc =
      p.acceleration + p.angular_acceleration.cross(r) +
      p.angular_velocity.cross(p.angular_velocity.cross(r));
  EXPECT_LT((v - (position(b) - position(a)) / (2 * h)).norm(), 1e-9);
  EXPECT_LT(
      (acc - (position(b) - 2 * position(s) + position(a)) / (h * h)).norm(),
      1e-4);
}

TEST(PrescribedMotionTest, PitchPlungeFlapKinematics) {
  for (double ramp : {0.0, 0.5}) {
    const auto pitch = MakePitch(Params(ramp));
    const auto plunge = MakePlunge(Params(ramp));
    const auto flap = MakeFlap(Params(ramp));
    for (double t : {0.3, 5.0, 11.0, 30.0}) {
      ExpectConsistent(*pitch, t);
      ExpectConsistent(*plunge, t);
      ExpectConsistent(*flap, t);
    }
  }
  // After the ramp: the exact harmonic laws.
  const double t = 40.0, k = 0.3;
  const double delta = 1.5 * kDeg * std::sin(k * t);
  EXPECT_NEAR(MakePitch(Params(0.5))->At(t).theta, 2 * kDeg + delta, 1e-15);
  EXPECT_NEAR(MakePlunge(Params(0.5))->At(t).alpha, 2 * kDeg + delta, 1e-15);
  EXPECT_EQ(MakePlunge(Params(0.5))->At(t).theta, 2 * kDeg);
  EXPECT_EQ(MakeFlap(Params(0.5))->At(t).alpha, 2 * kDeg);
  EXPECT_NEAR(MakeFlap(Params(0.5))->At(t).q, 1.5 * kDeg * k * std::cos(k * t),
              1e-15);
}

TEST(PrescribedMotionTest, RampStartsAtRestAndJoinsSmoothly) {
  const auto pitch = MakePitch(Params(0.5));
  const MotionState start = pitch->At(0.0);
  EXPECT_EQ(start.theta, 2 * kDeg);
  EXPECT_EQ(start.theta_rate, 0.0);
  EXPECT_EQ(start.theta_acceleration, 0.0);
  const double end = 0.5 * 2 * M_PI / 0.3;
  const MotionState a = pitch->At(end - 1e-9), b = pitch->At(end + 1e-9);
  EXPECT_NEAR(a.theta_rate, b.theta_rate, 1e-9);
  EXPECT_NEAR(a.theta_acceleration, b.theta_acceleration, 1e-8);
}

TEST(PrescribedMotionTest, RotaryIsAFrozenAttitudeWithARate) {
  const auto rotary = MakeRotary(3 * kDeg, 0.01);
  const MotionState a = rotary->At(0.0), b = rotary->At(100.0);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(b.q, 0.01);
  const flow::RigidPose p = PoseOf(b, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.angular_velocity, Eigen::Vector3d(0.0, 0.01, 0.0));
  EXPECT_TRUE(
      p.rotation.isApprox(Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d::UnitY())
                              .toRotationMatrix()));
}

}  // namespace
}  // namespace dynderiv::motion
