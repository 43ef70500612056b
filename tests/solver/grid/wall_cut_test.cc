// Zero-thickness walls cut into block cuts: the fin-on-wall grid covers
// every face cell once, its interfaces check, and its wall is exactly the
// fin, on both sides; bad cuts are refused naming what is wrong.
#include "solver/grid/wall_cut.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/grid/block_split.h"
#include "solver/grid/fin_on_wall_grid.h"
#include "tests/solver/grid/patch_area.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

FinOnWallGridOptions Fin() {
  FinOnWallGridOptions o;
  o.span = 0.75;
  o.upstream_length = 0.25;
  o.outboard_length = 0.5;
  o.height = 0.8;
  o.cells_per_chord = 8;
  o.normal = 5;
  o.normal_stretching = 1.5;
  return o;
}

// The bounds of a patch's nodes.
struct PatchBounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
};

PatchBounds Bounds(const StructuredGrid& g, const BoundaryPatch& p) {
  const StructuredBlock& b = g.blocks[p.block];
  const NodeBox box = PatchBox(b, p);
  PatchBounds e;
  for (int k = box.lo[2]; k <= box.hi[2]; ++k) {
    for (int j = box.lo[1]; j <= box.hi[1]; ++j) {
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) {
        e.lo = e.lo.cwiseMin(b.Point(i, j, k));
        e.hi = e.hi.cwiseMax(b.Point(i, j, k));
      }
    }
  }
  return e;
}

TEST(FinOnWallGridTest, CoversEveryFaceOnceAndTheWallIsTheFin) {
  auto grid = GenerateFinOnWallGrid(Fin());
  ASSERT_TRUE(grid.ok()) << grid.status();
  ASSERT_EQ(grid->blocks.size(), 2u);
  EXPECT_EQ(grid->interfaces.size(), 2u);  // ahead, outboard; behind is empty
  for (auto& c : grid->interfaces) {
    EXPECT_TRUE(CheckInterface(*grid, "interface", c).ok());
  }
  for (const auto& face : FaceCoverage(*grid)) {
    for (int covered : face) ASSERT_EQ(covered, 1);
  }
  int walls = 0;
  for (const BoundaryPatch& p : grid->patches) {
    if (p.kind != BoundaryKind::kWall) continue;
    ++walls;
    EXPECT_NEAR(testing::PatchArea(*grid, p), 0.75, 1e-12);
    const PatchBounds e = Bounds(*grid, p);
    EXPECT_NEAR(e.lo.x(), 0.0, 1e-12);
    EXPECT_NEAR(e.hi.x(), 1.0, 1e-12);
    EXPECT_NEAR(e.lo.y(), 0.0, 1e-12);
    EXPECT_NEAR(e.hi.y(), 0.75, 1e-12);
    EXPECT_NEAR(e.lo.z(), 0.0, 1e-12);
    EXPECT_NEAR(e.hi.z(), 0.0, 1e-12);
  }
  EXPECT_EQ(walls, 2);  // the fin's two sides
}

TEST(FinOnWallGridTest, RefusesASpanOffTheGridLines) {
  FinOnWallGridOptions o = Fin();
  o.span = 0.7;
  auto grid = GenerateFinOnWallGrid(o);
  ASSERT_FALSE(grid.ok());
  EXPECT_THAT(grid.status().message(), HasSubstr("span 0.7"));
  o = Fin();
  o.height = -1.0;
  EXPECT_THAT(GenerateFinOnWallGrid(o).status().message(),
              HasSubstr("height is -1"));
  o = Fin();
  o.leading_edge_sweep = -0.1;
  EXPECT_THAT(GenerateFinOnWallGrid(o).status().message(),
              HasSubstr("leading_edge_sweep is -0.1 rad; it must be in [0, "
                        "1.5)"));
}

StructuredGrid Box() {
  StructuredGrid g;
  g.blocks.emplace_back(9, 7, 5);
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 9; ++i)
        g.blocks[0].SetPoint(i, j, k, {double(i), double(j), double(k)});
    }
  }
  for (int f = 0; f < 6; ++f) {
    g.patches.push_back(
        {0, static_cast<BlockFace>(f), BoundaryKind::kFarField});
  }
  return g;
}

TEST(WallCutTest, AWallInTheMiddleOfAPatchLeavesFourAroundIt) {
  // The j_min face (index 2): tangential k then i.
  const NodeBox hole{{2, 0, 1}, {5, 0, 3}};
  auto cut = CutWallIntoPatch(Box(), 2, hole, BoundaryKind::kSymmetry);
  ASSERT_TRUE(cut.ok()) << cut.status();
  EXPECT_EQ(cut->patches.size(), 6u - 1 + 4 + 1);
  for (const auto& face : FaceCoverage(*cut)) {
    for (int covered : face) ASSERT_EQ(covered, 1);
  }
  EXPECT_EQ(cut->patches.back().kind, BoundaryKind::kSymmetry);
  EXPECT_EQ(PatchBox(cut->blocks[0], cut->patches.back()), hole);
}

TEST(WallCutTest, AWallAtACornerOfAnInterfaceLeavesTwoInterfaces) {
  auto split = SplitBlock(Box(), 0, 0, 4);
  ASSERT_TRUE(split.ok());
  ASSERT_EQ(split->interfaces.size(), 1u);
  auto cut = CutWallIntoInterface(*split, 0, {{4, 0, 0}, {4, 3, 2}});
  ASSERT_TRUE(cut.ok()) << cut.status();
  EXPECT_EQ(cut->interfaces.size(), 2u);
  for (auto& c : cut->interfaces) {
    EXPECT_TRUE(CheckInterface(*cut, "interface", c).ok());
  }
  for (const auto& face : FaceCoverage(*cut)) {
    for (int covered : face) ASSERT_EQ(covered, 1);
  }
}

TEST(WallCutTest, RefusesWallsThatAreNotInside) {
  auto split = SplitBlock(Box(), 0, 0, 4);
  ASSERT_TRUE(split.ok());
  EXPECT_THAT(CutWallIntoInterface(*split, 1, {{4, 0, 0}, {4, 3, 2}})
                  .status()
                  .message(),
              HasSubstr("interface 1: the grid has 1 interfaces"));
  EXPECT_THAT(CutWallIntoInterface(*split, 0, {{4, 0, 0}, {4, 9, 2}})
                  .status()
                  .message(),
              HasSubstr("reaches outside"));
  EXPECT_THAT(CutWallIntoInterface(*split, 0, {{4, 2, 0}, {4, 2, 2}})
                  .status()
                  .message(),
              HasSubstr("at least one cell each way"));
  EXPECT_THAT(CutWallIntoInterface(*split, 0, {{3, 0, 0}, {4, 2, 2}})
                  .status()
                  .message(),
              HasSubstr("not a rectangle"));
}

}  // namespace
}  // namespace dynderiv::grid
