// Sections: areas against closed forms and against Green's theorem on the
// contour, normals against the contour's own tangent.
#include "solver/geometry/section_shape.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dynderiv::geometry {
namespace {

using ::testing::HasSubstr;

// ½∮(x dy − y dx) by the trapezoidal rule on the (cosine-spaced) contour.
double GreenArea(const SectionShape& s, int n) {
  double area = 0.0;
  ContourPoint a = s.AtParameter(0.0);
  for (int m = 1; m <= n; ++m) {
    const ContourPoint b = s.AtParameter(static_cast<double>(m) / n);
    area += 0.5 * (a.x * b.y - b.x * a.y);
    a = b;
  }
  return area;
}

void ExpectNormalsOutward(const SectionShape& s) {
  const double h = 1e-7;
  for (int m = 1; m < 100; ++m) {
    const double u = m / 100.0;
    if (m == 50) continue;  // the leading edge
    const ContourPoint p = s.AtParameter(u);
    const ContourPoint a = s.AtParameter(u - h), b = s.AtParameter(u + h);
    const double tx = b.x - a.x, ty = b.y - a.y;
    const double t = std::hypot(tx, ty);
    EXPECT_NEAR(std::hypot(p.normal_x, p.normal_y), 1.0, 1e-12);
    EXPECT_NEAR((p.normal_x * tx + p.normal_y * ty) / t, 0.0, 1e-5) << u;
    // Counterclockwise contour: the outward normal is the tangent turned −90°.
    EXPECT_NEAR((tx * p.normal_y - ty * p.normal_x) / t, -1.0, 1e-5) << u;
  }
}

TEST(SectionShapeTest, DiamondAndBiconvexAreas) {
  auto diamond = MakeSection({.shape = SectionParams::Shape::kDiamond,
                              .thickness_ratio = 0.06,
                              .chord = 2.0});
  ASSERT_TRUE(diamond.ok()) << diamond.status();
  EXPECT_NEAR((*diamond)->Area(), 0.5 * 0.06 * 4.0, 1e-15);
  // Vertices of the diamond are sample points for n divisible by 4.
  EXPECT_NEAR(GreenArea(**diamond, 400), (*diamond)->Area(), 1e-14);
  ExpectNormalsOutward(**diamond);
  const ContourPoint te = (*diamond)->AtParameter(0.0);
  EXPECT_DOUBLE_EQ(te.x, 2.0);
  EXPECT_DOUBLE_EQ(te.normal_x, 1.0);
  EXPECT_DOUBLE_EQ((*diamond)->AtParameter(0.5).normal_x, -1.0);

  auto biconvex = MakeSection({.shape = SectionParams::Shape::kBiconvex,
                               .thickness_ratio = 0.1,
                               .chord = 1.0});
  ASSERT_TRUE(biconvex.ok()) << biconvex.status();
  // Thin-arc limit (2/3)·t·c² plus the exact segment's correction.
  EXPECT_NEAR((*biconvex)->Area(), 2.0 / 3.0 * 0.1, 2e-4);
  EXPECT_NEAR(GreenArea(**biconvex, 4000), (*biconvex)->Area(), 1e-7);
  EXPECT_NEAR((*biconvex)->AtParameter(0.25).y, 0.05, 1e-15);
  ExpectNormalsOutward(**biconvex);
}

TEST(SectionShapeTest, Naca) {
  auto naca = MakeSection({.shape = SectionParams::Shape::kNaca4Digit,
                           .naca_digits = "0012",
                           .chord = 1.0});
  ASSERT_TRUE(naca.ok()) << naca.status();
  // Abbott & von Doenhoff's thickness integral with the closed trailing edge:
  // 2·5t·(0.2969·2/3 − 0.126/2 − 0.3516/3 + 0.2843/4 − 0.1036/5).
  const double exact =
      10 * 0.12 *
      (0.2969 * 2 / 3 - 0.126 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5);
  EXPECT_NEAR((*naca)->Area(), exact, 1e-9);
  EXPECT_NEAR(GreenArea(**naca, 4000), exact, 1e-6);
  EXPECT_NEAR((*naca)->AtParameter(0.5).normal_x, -1.0, 1e-15);
  ExpectNormalsOutward(**naca);

  auto cambered = MakeSection({.shape = SectionParams::Shape::kNaca4Digit,
                               .naca_digits = "2412",
                               .chord = 1.0});
  ASSERT_TRUE(cambered.ok());
  ExpectNormalsOutward(**cambered);
  // Camber raises the mid-chord mean line: upper surface above −lower.
  EXPECT_GT((*cambered)->AtParameter(0.25).y,
            -(*cambered)->AtParameter(0.75).y);
  EXPECT_NEAR(GreenArea(**cambered, 4000), exact, 2e-4);
}

TEST(SectionShapeTest, BadParametersAreNamed) {
  EXPECT_THAT(MakeSection({.shape = SectionParams::Shape::kDiamond,
                           .thickness_ratio = 0.5,
                           .chord = 1.0})
                  .status()
                  .message(),
              HasSubstr("thickness_ratio = 0.5: must be in (0, 0.3]"));
  EXPECT_THAT(MakeSection({.shape = SectionParams::Shape::kBiconvex,
                           .thickness_ratio = 0.05,
                           .chord = 0.0})
                  .status()
                  .message(),
              HasSubstr("chord = 0"));
  for (const char* digits : {"12", "00a2", "0000", "0035", "2012"}) {
    EXPECT_THAT(MakeSection({.shape = SectionParams::Shape::kNaca4Digit,
                             .naca_digits = digits,
                             .chord = 1.0})
                    .status()
                    .message(),
                HasSubstr("naca_digits"))
        << digits;
  }
}

}  // namespace
}  // namespace dynderiv::geometry
