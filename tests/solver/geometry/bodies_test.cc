// Bodies of revolution against closed forms written independently here, and
// against numerical integration of their own meridians.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "absl/strings/str_format.h"
#include "solver/geometry/analytic_bodies.h"
#include "solver/geometry/profile_body.h"

namespace dynderiv::geometry {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

// π∫r² dx and 2π∫r ds by the midpoint rule on the meridian itself.
void IntegrateMeridian(const BodyOfRevolution& body, int n, double* volume,
                       double* area) {
  *volume = 0.0;
  *area = 0.0;
  MeridianPoint a = body.AtArc(0.0);
  for (int m = 1; m <= n; ++m) {
    const MeridianPoint b = body.AtArc(body.ArcLength() * m / n);
    const double r = 0.5 * (a.r + b.r);
    *volume += kPi * r * r * (b.x - a.x);
    *area += 2.0 * kPi * r * std::hypot(b.x - a.x, b.r - a.r);
    a = b;
  }
}

// The normal is a unit vector perpendicular to the tangent and points away
// from the axis side of the curve.
void ExpectNormalsConsistent(const BodyOfRevolution& body) {
  const double h = 1e-6 * body.ArcLength();
  for (int m = 1; m < 50; ++m) {
    const double s = body.ArcLength() * m / 50.0;
    const MeridianPoint p = body.AtArc(s);
    const MeridianPoint a = body.AtArc(s - h), b = body.AtArc(s + h);
    const double tx = (b.x - a.x) / (2 * h), tr = (b.r - a.r) / (2 * h);
    EXPECT_NEAR(std::hypot(p.normal_x, p.normal_r), 1.0, 1e-12);
    EXPECT_NEAR(std::hypot(tx, tr), 1.0, 1e-6) << "s is arc length";
    EXPECT_NEAR(p.normal_x * tx + p.normal_r * tr, 0.0, 1e-6);
    // Turned +90° from the direction of travel (body on the right).
    EXPECT_NEAR(tx * p.normal_r - tr * p.normal_x, 1.0, 1e-6);
  }
}

TEST(SharpConeTest, MatchesClosedForms) {
  auto cone = MakeSharpCone({.half_angle_deg = 10.0, .length = 3.0});
  ASSERT_TRUE(cone.ok()) << cone.status();
  const double r = 3.0 * std::tan(10.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ((*cone)->BaseRadius(), r);
  EXPECT_DOUBLE_EQ((*cone)->BaseX(), 3.0);
  EXPECT_NEAR((*cone)->Volume(), kPi * r * r * 3.0 / 3.0, 1e-14);
  EXPECT_NEAR((*cone)->WettedArea(), kPi * r * std::hypot(r, 3.0), 1e-13);
  EXPECT_NEAR((*cone)->ArcLength(), std::hypot(r, 3.0), 1e-14);
  EXPECT_EQ((*cone)->NoseRadius(), 0.0);
  ExpectNormalsConsistent(**cone);
}

TEST(BluntConeTest, CapPlusFrustum) {
  const double theta = 10.0 * kPi / 180.0, rn = 0.15, rb = 0.5;
  auto body = MakeBluntCone(
      {.half_angle_deg = 10.0, .nose_radius = rn, .base_radius = rb});
  ASSERT_TRUE(body.ok()) << body.status();
  const double h = rn * (1.0 - std::sin(theta));  // cap height
  const double r1 = rn * std::cos(theta);
  const double len = (rb - r1) / std::tan(theta);
  const double volume = kPi * h * h * (3 * rn - h) / 3 +
                        kPi * len * (r1 * r1 + r1 * rb + rb * rb) / 3;
  const double area =
      2 * kPi * rn * h + kPi * (r1 + rb) * std::hypot(len, rb - r1);
  EXPECT_NEAR((*body)->Volume(), volume, 1e-14);
  EXPECT_NEAR((*body)->WettedArea(), area, 1e-13);
  EXPECT_NEAR((*body)->BaseX(), h + len, 1e-14);
  double v, a;
  IntegrateMeridian(**body, 20000, &v, &a);
  EXPECT_NEAR(v, volume, 1e-7);
  EXPECT_NEAR(a, area, 1e-7);
  // The nose point faces the flow.
  EXPECT_NEAR((*body)->AtArc(0.0).normal_x, -1.0, 1e-15);
  ExpectNormalsConsistent(**body);
}

TEST(OgiveCylinderTest, TangentOgiveAgainstItsExplicitRadius) {
  auto body = MakeOgiveCylinder({.diameter = 1.0,
                                 .nose_length_calibers = 3.0,
                                 .total_length_calibers = 9.0});
  ASSERT_TRUE(body.ok()) << body.status();
  const double radius = 0.5, ln = 3.0;
  const double rho = (radius * radius + ln * ln) / (2 * radius);
  // r(x) = √(ρ² − (Ln − x)²) + R − ρ on the nose: Simpson's rule for π∫r²dx
  // and 2π∫r√(1+r'²)dx.
  const int n = 20000;
  double volume = 0.0, area = 0.0;
  for (int m = 0; m <= n; ++m) {
    const double x = ln * m / n;
    const double root = std::sqrt(rho * rho - (ln - x) * (ln - x));
    const double r = root + radius - rho;
    const double slope = (ln - x) / root;
    const double w = (m == 0 || m == n) ? 1 : (m % 2 ? 4 : 2);
    volume += w * kPi * r * r;
    area += w * 2 * kPi * r * std::sqrt(1 + slope * slope);
  }
  volume *= ln / (3 * n);
  area *= ln / (3 * n);
  volume += kPi * radius * radius * 6.0;
  area += 2 * kPi * radius * 6.0;
  EXPECT_NEAR((*body)->Volume(), volume, 1e-10);
  EXPECT_NEAR((*body)->WettedArea(), area, 1e-10);
  EXPECT_NEAR((*body)->BaseRadius(), 0.5, 1e-15);
  EXPECT_NEAR((*body)->BaseX(), 9.0, 1e-15);
  // Semi-vertex angle of a tangent ogive: 2·atan(R/Ln).
  EXPECT_NEAR((*body)->FlankAngle(), 2 * std::atan(radius / ln), 1e-14);
  // Tangent to the cylinder at the junction.
  const MeridianPoint joint = (*body)->AtArc(rho * (*body)->FlankAngle());
  EXPECT_NEAR(joint.x, 3.0, 1e-12);
  EXPECT_NEAR(joint.normal_r, 1.0, 1e-12);
  ExpectNormalsConsistent(**body);
}

TEST(OgiveCylinderTest, PureOgiveHasNoCylinder) {
  auto body = MakeOgiveCylinder({.diameter = 2.0,
                                 .nose_length_calibers = 2.0,
                                 .total_length_calibers = 2.0});
  ASSERT_TRUE(body.ok()) << body.status();
  EXPECT_NEAR((*body)->BaseX(), 4.0, 1e-14);
}

TEST(ProfileBodyTest, ConvergesToTheSampledShape) {
  // A hemisphere-cylinder sampled at n points: volume and area approach the
  // exact (2/3)πR³ + πR²L and 2πR² + 2πRL as the sampling is refined.
  auto error = [](int n) {
    std::vector<ProfilePoint> points;
    for (int m = 0; m <= n; ++m) {
      const double phi = kPi * (1.0 - 0.5 * m / n);
      points.push_back({1.0 + std::cos(phi), m == 0 ? 0.0 : std::sin(phi)});
    }
    for (int m = 1; m <= n; ++m) points.push_back({1.0 + 2.0 * m / n, 1.0});
    auto body = ProfileBody::Create(points);
    EXPECT_TRUE(body.ok()) << body.status();
    EXPECT_GT((*body)->NoseRadius(), 0.9);
    EXPECT_LT((*body)->NoseRadius(), 1.1);
    ExpectNormalsConsistent(**body);
    const double volume = 2.0 * kPi / 3.0 + kPi * 2.0;
    return std::abs((*body)->Volume() - volume) / volume;
  };
  const double coarse = error(8), fine = error(32);
  EXPECT_LT(fine, 2e-3);
  EXPECT_LT(fine, coarse / 4.0);
}

TEST(ProfileBodyTest, BadPointsAreNamed) {
  EXPECT_THAT(ProfileBody::Create({{0, 0}, {1, 1}}).status().message(),
              HasSubstr("at least 3"));
  EXPECT_THAT(ProfileBody::Create({{0, 0}, {1, 1}, {1, 2}}).status().message(),
              HasSubstr("points[2].x = 1: must be greater than points[1].x"));
  EXPECT_THAT(
      ProfileBody::Create({{0, 0.1}, {1, 1}, {2, 2}}).status().message(),
      HasSubstr("points[0].r = 0.1: must be 0"));
  EXPECT_THAT(ProfileBody::Create({{0, 0}, {1, 0}, {2, 2}}).status().message(),
              HasSubstr("points[1].r = 0: must be > 0"));
  EXPECT_THAT(
      ProfileBody::Create({{0, 0}, {1, NAN}, {2, 2}}).status().message(),
      HasSubstr("points[1]"));
}

TEST(AnalyticBodiesTest, BadParametersAreNamed) {
  for (double angle : {0.0, -5.0, 60.0, 75.0, double(NAN)}) {
    auto cone = MakeSharpCone({.half_angle_deg = angle, .length = 1.0});
    EXPECT_THAT(cone.status().message(),
                HasSubstr("half_angle_deg = " + absl::StrFormat("%g", angle)));
    EXPECT_THAT(cone.status().message(), HasSubstr("(0, 60)"));
  }
  EXPECT_THAT(
      MakeSharpCone({.half_angle_deg = 10, .length = 0}).status().message(),
      HasSubstr("length = 0: must be"));
  EXPECT_THAT(
      MakeBluntCone(
          {.half_angle_deg = 10, .nose_radius = 0.5, .base_radius = 0.5})
          .status()
          .message(),
      HasSubstr("nose_radius = 0.5: must be smaller than base_radius"));
  EXPECT_THAT(MakeBluntCone(
                  {.half_angle_deg = 10, .nose_radius = -1, .base_radius = 0.5})
                  .status()
                  .message(),
              HasSubstr("nose_radius = -1"));
  EXPECT_THAT(MakeOgiveCylinder({.diameter = 1,
                                 .nose_length_calibers = 5,
                                 .total_length_calibers = 3})
                  .status()
                  .message(),
              HasSubstr("nose cannot be longer than the body"));
  EXPECT_THAT(MakeOgiveCylinder({.diameter = -1,
                                 .nose_length_calibers = 3,
                                 .total_length_calibers = 5})
                  .status()
                  .message(),
              HasSubstr("diameter = -1"));
}

}  // namespace
}  // namespace dynderiv::geometry
