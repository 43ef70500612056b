// Euler-angle kinematics against a numerical derivative of the attitude,
// and the sign convention: positive pitch raises the nose.
#include <gtest/gtest.h>

#include "solver/flow/flow_block.h"

namespace dynderiv::flow {
namespace {

TEST(RigidPoseTest, AngularVelocityIsTheDerivativeOfTheAttitude) {
  auto angles = [](double t) {
    return std::array<double, 3>{0.3 * std::sin(t), 0.2 * std::cos(0.7 * t),
                                 0.5 * t};
  };
  const double t = 0.8, h = 1e-6;
  const auto a = angles(t), am = angles(t - h), ap = angles(t + h);
  const Eigen::Matrix3d r = EulerRotation(a[0], a[1], a[2]);
  const Eigen::Matrix3d dr = (EulerRotation(ap[0], ap[1], ap[2]) -
                              EulerRotation(am[0], am[1], am[2])) /
                             (2 * h);
  // Ṙ = [ω]× R.
  const Eigen::Matrix3d skew = dr * r.transpose();
  const Eigen::Vector3d numeric(skew(2, 1), skew(0, 2), skew(1, 0));
  const Eigen::Vector3d omega = EulerAngularVelocity(
      a[0], a[1], a[2], (ap[0] - am[0]) / (2 * h), (ap[1] - am[1]) / (2 * h),
      (ap[2] - am[2]) / (2 * h));
  EXPECT_LT((omega - numeric).norm(), 1e-8);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(RigidPoseTest, PositivePitchRaisesTheNose) {
  const Eigen::Matrix3d r = EulerRotation(0.1, 0.0, 0.0);
  const Eigen::Vector3d nose = r * Eigen::Vector3d(-1.0, 0.0, 0.0);
  EXPECT_GT(nose.z(), 0.0);
}

}  // namespace
}  // namespace dynderiv::flow
