// The flat-plate H-grid: spacings as asked, the plate's patches where the
// plate is, and errors that name the field to change.
#include "solver/grid/flat_plate_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/grid/block_metrics.h"
#include "solver/grid/grid_quality.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

FlatPlateGridOptions Options() {
  FlatPlateGridOptions o;
  o.length = 2.0;
  o.upstream_length = 0.5;
  o.height = 1.0;
  o.leading_edge_spacing = 2e-3;
  o.along = 48;
  o.normal = 48;
  o.wall_spacing = 1e-4;
  o.growth_limit = 1.2;
  return o;
}

TEST(FlatPlateGridTest, SpacingsPatchesAndExtentAreAsAsked) {
  const FlatPlateGridOptions o = Options();
  auto grid = GenerateFlatPlateGrid(o);
  ASSERT_TRUE(grid.ok()) << grid.status();
  ASSERT_EQ(grid->blocks.size(), 1u);
  const StructuredBlock& b = grid->blocks[0];
  const int upstream = FlatPlateUpstreamCells(o);
  // The fewest cells from 2e-3 growing by 1.2 that reach 0.5: 2e-3·(1.2ⁿ −
  // 1)/0.2 >= 0.5 gives n = 22 (21 reach 0.450).
  EXPECT_EQ(upstream, 22);
  EXPECT_EQ(b.ni(), upstream + o.along + 1);
  EXPECT_EQ(b.nj(), 2);
  EXPECT_EQ(b.nk(), o.normal + 1);
  EXPECT_DOUBLE_EQ(b.Point(0, 0, 0).x(), -0.5);
  EXPECT_DOUBLE_EQ(b.Point(upstream, 0, 0).x(), 0.0);
  EXPECT_DOUBLE_EQ(b.Point(b.ni() - 1, 0, 0).x(), 2.0);
  EXPECT_DOUBLE_EQ(b.Point(0, 0, b.nk() - 1).z(), 1.0);
  EXPECT_NEAR(b.Point(upstream + 1, 0, 0).x(), 2e-3, 1e-15);
  EXPECT_NEAR(b.Point(upstream - 1, 0, 0).x(), -2e-3, 1e-15);
  EXPECT_NEAR(b.Point(5, 1, 1).z(), 1e-4, 1e-15);
  // The span is y = −1 to 0, as a section's.
  EXPECT_DOUBLE_EQ(b.Point(3, 0, 3).y(), -1.0);
  EXPECT_DOUBLE_EQ(b.Point(3, 1, 3).y(), 0.0);
  // Right-handed: every volume positive.
  std::vector<BlockMetrics> metrics = {ComputeMetrics(b)};
  EXPECT_TRUE(CheckPositiveVolumes(AssessQuality(*grid, metrics)).ok());
  // k_min: symmetry ahead of the leading edge, wall from it on.
  int k_min = 0;
  for (const BoundaryPatch& p : grid->patches) {
    if (p.face != BlockFace::kKMin) continue;
    ++k_min;
    if (p.kind == BoundaryKind::kSymmetry) {
      EXPECT_EQ(p.begin[0], 0);
      EXPECT_EQ(p.end[0], upstream);
    } else {
      EXPECT_EQ(p.kind, BoundaryKind::kWall);
      EXPECT_EQ(p.begin[0], upstream);
      EXPECT_EQ(p.end[0], -1);
    }
  }
  EXPECT_EQ(k_min, 2);
  EXPECT_EQ(grid->patches[1].face, BlockFace::kIMax);
  EXPECT_EQ(grid->patches[1].kind, BoundaryKind::kPressureOutlet);
}

TEST(FlatPlateGridTest, CellsThatCannotSpanThePlateNameTheField) {
  FlatPlateGridOptions o = Options();
  o.along = 12;
  auto too_few = GenerateFlatPlateGrid(o);
  ASSERT_FALSE(too_few.ok());
  EXPECT_THAT(too_few.status().message(), HasSubstr("grid.axial = 12"));
  EXPECT_THAT(too_few.status().message(), HasSubstr("use grid.axial >= "));
  o = Options();
  o.leading_edge_spacing = 0.05;
  auto coarse = GenerateFlatPlateGrid(o);
  ASSERT_FALSE(coarse.ok());
  EXPECT_THAT(coarse.status().message(),
              HasSubstr("geometry.flat_plate.leading_edge_spacing"));
  o = Options();
  o.normal = 10;
  auto short_normal = GenerateFlatPlateGrid(o);
  ASSERT_FALSE(short_normal.ok());
  EXPECT_THAT(short_normal.status().message(), HasSubstr("grid.normal = 10"));
}

}  // namespace
}  // namespace dynderiv::grid
