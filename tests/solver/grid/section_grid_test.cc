// The section O-grid: valid, closed, periodic seam, exact planes, spacing,
// and second-order convergence of the area between section and far field.
#include "solver/grid/section_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/grid/block_metrics.h"
#include "solver/grid/grid_quality.h"

namespace dynderiv::grid {
namespace {

using geometry::SectionParams;

std::unique_ptr<geometry::SectionShape> Section(SectionParams::Shape shape) {
  SectionParams p;
  p.shape = shape;
  p.thickness_ratio = 0.06;
  p.naca_digits = "0012";
  p.chord = 1.0;
  return *geometry::MakeSection(p);
}

SectionGridOptions Options(int around) {
  SectionGridOptions o;
  o.around = around;
  o.normal = 48;
  o.wall_spacing = 2e-3;
  o.growth_limit = 1.2;
  o.far_field_radius = 8.0;
  return o;
}

TEST(SectionGridTest, ValidClosedPeriodicAndPlanar) {
  for (auto shape :
       {SectionParams::Shape::kDiamond, SectionParams::Shape::kBiconvex,
        SectionParams::Shape::kNaca4Digit}) {
    const auto section = Section(shape);
    auto grid = GenerateSectionGrid(*section, Options(96));
    ASSERT_TRUE(grid.ok()) << grid.status();
    const StructuredBlock& b = grid->blocks[0];
    ASSERT_EQ(b.nj(), 2);
    const BlockMetrics m = ComputeMetrics(b);
    const GridQuality q = AssessQuality(*grid, {m});
    EXPECT_EQ(q.non_positive_volumes, 0);
    EXPECT_LT(q.max_closure_error, 1e-14);
    EXPECT_EQ(q.degenerate_faces, 0);
    for (int k = 0; k < b.nk(); ++k) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(b.Point(0, j, k), b.Point(b.ni() - 1, j, k));  // seam
        for (int i = 0; i < b.ni(); ++i) {
          ASSERT_EQ(b.y()[b.Index(i, j, k)], -j * 1.0);
        }
      }
    }
    for (int i = 0; i < b.ni(); ++i) {
      EXPECT_NEAR((b.Point(i, 0, 1) - b.Point(i, 0, 0)).norm(), 2e-3, 2e-7);
      EXPECT_NEAR(
          (b.Point(i, 0, b.nk() - 1) - Eigen::Vector3d(0.5, 0, 0)).norm(), 8.0,
          1e-12);
    }
    EXPECT_EQ(grid->patches[0].kind, grid::BoundaryKind::kPeriodic);
    EXPECT_EQ(grid->patches[2].kind, grid::BoundaryKind::kSymmetry);
  }
}

TEST(SectionGridTest, AreaConvergesAtSecondOrder) {
  for (auto shape :
       {SectionParams::Shape::kDiamond, SectionParams::Shape::kBiconvex}) {
    const auto section = Section(shape);
    const double exact = std::numbers::pi * 64.0 - section->Area();
    double error[3];
    for (int level = 0; level < 3; ++level) {
      auto grid = GenerateSectionGrid(*section, Options(32 << level));
      ASSERT_TRUE(grid.ok()) << grid.status();
      double volume = 0.0;
      for (double v : ComputeMetrics(grid->blocks[0]).volume) volume += v;
      error[level] = std::abs(volume - exact) / exact;
    }
    for (int level = 1; level < 3; ++level) {
      EXPECT_GT(error[level - 1] / error[level], 3.4);
      EXPECT_LT(error[level - 1] / error[level], 4.6);
    }
  }
}

TEST(SectionGridTest, FarFieldInsideTheSectionIsRejected) {
  const auto section = Section(SectionParams::Shape::kDiamond);
  SectionGridOptions o = Options(32);
  o.far_field_radius = 0.5;
  auto grid = GenerateSectionGrid(*section, o);
  ASSERT_FALSE(grid.ok());
  EXPECT_NE(grid.status().message().find("grid.outer_distance"),
            std::string::npos);
}

}  // namespace
}  // namespace dynderiv::grid
