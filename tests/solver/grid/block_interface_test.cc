// Block-to-block connectivity: splitting, reindexing, matching coincident
// faces and checking 1-to-1 interfaces, against the geometry itself (the
// nodes an interface maps must be the same points).
#include "solver/grid/block_interface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/grid/block_metrics.h"
#include "solver/grid/block_split.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

// A distorted box, periodic in j (its j faces are the planes y = 0 and 1),
// with two patches on one face.
StructuredGrid Box(int ci, int cj, int ck) {
  return flow::testing::PatchedBox(ci, cj, ck);
}

void ExpectSound(StructuredGrid& g) {
  for (size_t n = 0; n < g.interfaces.size(); ++n) {
    EXPECT_TRUE(
        CheckInterface(g, "interface " + std::to_string(n), g.interfaces[n])
            .ok())
        << CheckInterface(g, "interface", g.interfaces[n]).message();
  }
  const auto cover = FaceCoverage(g);
  for (size_t f = 0; f < cover.size(); ++f) {
    for (int c : cover[f]) {
      ASSERT_EQ(c, 1) << "block " << f / 6 << " face "
                      << BlockFaceName(static_cast<BlockFace>(f % 6));
    }
  }
  for (const StructuredBlock& b : g.blocks) {
    const BlockMetrics m = ComputeMetrics(b);
    EXPECT_GT(*std::min_element(m.volume.begin(), m.volume.end()), 0.0);
  }
}

bool SameConnections(const std::vector<BlockInterface>& a,
                     const std::vector<BlockInterface>& b) {
  if (a.size() != b.size()) return false;
  return std::all_of(a.begin(), a.end(), [&](const BlockInterface& c) {
    return std::any_of(b.begin(), b.end(), [&](const BlockInterface& o) {
      return o == c || o == Reversed(c);
    });
  });
}

TEST(BlockInterfaceTest, ThereAreTwentyFourRightHandedOrientations) {
  EXPECT_EQ(RightHandedTransforms().size(), 24u);
}

TEST(BlockInterfaceTest, ReversedTwiceIsTheSameConnection) {
  StructuredGrid g = *SplitBlock(Box(8, 6, 4), 0, 0, 3);
  g = *ReindexBlock(g, 1, {-3, 1, -2});
  for (const BlockInterface& c : g.interfaces) {
    EXPECT_EQ(Reversed(Reversed(c)), c);
    const BlockInterface r = Reversed(c);
    EXPECT_EQ(DonorNode(r, DonorNode(c, c.begin)), c.begin);
    EXPECT_EQ(DonorNode(r, DonorNode(c, c.end)), c.end);
  }
}

TEST(BlockInterfaceTest, SplitsCoverEveryFaceOnceInEveryOrientation) {
  for (const auto& t : RightHandedTransforms()) {
    StructuredGrid g = *SplitBlock(Box(8, 6, 4), 0, 0, 3);  // i
    g = *SplitBlock(g, 1, 1, 2);                            // j, the seam
    g = *SplitBlock(g, 0, 2, 3);                            // k, the wall
    g = *ReindexBlock(g, 1, t);
    g = *ReindexBlock(g, 2, {t[1], t[2], t[0]});
    ASSERT_EQ(g.blocks.size(), 4u);
    ExpectSound(g);
    EXPECT_EQ(g.CellCount(), 8 * 6 * 4);
  }
}

TEST(BlockInterfaceTest, MatchingCoincidentFacesFindsTheSplitsInterfaces) {
  for (const auto& t : RightHandedTransforms()) {
    StructuredGrid g = *SplitBlock(Box(8, 6, 4), 0, 0, 5);
    g = *SplitBlock(g, 0, 2, 2);
    g = *ReindexBlock(g, 1, t);
    const std::vector<BlockInterface> found = MatchBlockFaces(g);
    EXPECT_TRUE(SameConnections(found, g.interfaces))
        << "transform " << t[0] << " " << t[1] << " " << t[2] << ": "
        << found.size() << " found, " << g.interfaces.size() << " made";
  }
}

TEST(BlockInterfaceTest, MatchingFindsFacesSplitAtDifferentPlaces) {
  // Cut along i, then the two halves across j and k at different nodes:
  // no face contains another, each overlaps two.
  for (const auto& t : RightHandedTransforms()) {
    StructuredGrid g = *SplitBlock(Box(8, 6, 6), 0, 0, 4);
    g = *SplitBlock(g, 0, 1, 2);
    g = *SplitBlock(g, 1, 2, 4);
    g = *ReindexBlock(g, 3, t);
    ExpectSound(g);
    // The periodic seam (the box's j faces, a translation apart) is not
    // a coincidence.
    std::vector<BlockInterface> abutting;
    for (const BlockInterface& c : g.interfaces) {
      if (c.translation.norm() == 0.0) abutting.push_back(c);
    }
    ASSERT_EQ(abutting.size(), g.interfaces.size() - 1);
    EXPECT_TRUE(SameConnections(MatchBlockFaces(g), abutting))
        << MatchBlockFaces(g).size() << " found, " << abutting.size()
        << " made";
  }
}

TEST(BlockInterfaceTest, MatchingFindsAFaceAgainstPartOfAnother) {
  // Block 1 (k above block 0's upper half in i) abuts part of block 0's
  // k_max face.
  StructuredGrid g = Box(8, 4, 4);
  g.patches.clear();
  StructuredBlock top(5, 5, 3);
  const StructuredBlock& base = g.blocks[0];
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 5; ++j) {
      for (int i = 0; i < 5; ++i) {
        top.SetPoint(i, j, k,
                     base.Point(4 + i, j, 4) + Eigen::Vector3d(0, 0, 0.2 * k));
      }
    }
  }
  g.blocks.push_back(top);
  // The box's own periodic j faces are not coincident (y = 0 and y = 1).
  const auto found = MatchBlockFaces(g);
  ASSERT_EQ(found.size(), 1u);
  BlockInterface c = found[0];
  EXPECT_TRUE(CheckInterface(g, "interface 0", c).ok());
  const BlockInterface& on_base = c.block == 0 ? c : Reversed(c);
  EXPECT_EQ(on_base.begin, (NodeIndex{4, 0, 4}));
  EXPECT_EQ(on_base.end, (NodeIndex{8, 4, 4}));
}

TEST(BlockInterfaceTest, AnOGridCutIsMatchedWithItself) {
  // A ring, i around: its i faces coincide.
  StructuredGrid g;
  g.blocks.emplace_back(13, 3, 4);
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 13; ++i) {
        const double a = 2 * M_PI * (i % 12) / 12, r = 1.0 + 0.2 * k;
        g.blocks[0].SetPoint(i, j, k,
                             {r * std::cos(a), r * std::sin(a), 0.3 * j});
      }
    }
  }
  const auto found = MatchBlockFaces(g);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].block, 0);
  EXPECT_EQ(found[0].donor, 0);
  BlockInterface c = found[0];
  EXPECT_TRUE(CheckInterface(g, "interface 0", c).ok());
}

TEST(BlockInterfaceTest, CheckRefusesWhatTheSolverCannotUse) {
  const StructuredGrid g = *SplitBlock(Box(8, 6, 4), 0, 0, 3);
  const BlockInterface good = g.interfaces.back();
  {
    BlockInterface c = good;
    c.transform = {1, 1, 3};
    EXPECT_THAT(CheckInterface(g, "interface 7", c).message(),
                HasSubstr("interface 7 (block 0 face i_max to block 1 face "
                          "i_min): transform [1, 1, 3] is not a signed "
                          "permutation"));
  }
  {
    BlockInterface c = good;
    c.transform = {1, -2, 3};  // j reversed: the points do not meet
    EXPECT_THAT(CheckInterface(g, "interface 0", c).message(),
                HasSubstr("maps the range's end"));
    c.donor_end = DonorNode(c, c.end);
    c.donor_begin = DonorNode(c, c.begin);
  }
  {
    BlockInterface c = good;
    c.end[1] = 99;
    EXPECT_THAT(CheckInterface(g, "interface 0", c).message(),
                HasSubstr("outside the block"));
  }
  {
    BlockInterface c = good;
    c.donor = 5;
    EXPECT_THAT(CheckInterface(g, "interface 0", c).message(),
                HasSubstr("the grid has blocks 0 to 1"));
  }
  {
    StructuredGrid moved = g;
    StructuredBlock& b = moved.blocks[1];
    b.SetPoint(0, 2, 2, b.Point(0, 2, 2) + Eigen::Vector3d(0, 0.01, 0));
    BlockInterface c = good;
    EXPECT_THAT(CheckInterface(moved, "interface 0", c).message(),
                HasSubstr("do not match point for point"));
  }
  {
    BlockInterface c = good;
    c.transform[0] = -1;  // the normal's sign: the faces decide it
    EXPECT_TRUE(CheckInterface(g, "interface 0", c).ok());
    EXPECT_EQ(c.transform[0], 1);
  }
}

TEST(BlockInterfaceTest, SplitRefusesANodeOutsideTheBlock) {
  EXPECT_THAT(SplitBlock(Box(8, 6, 4), 0, 0, 8).status().message(),
              HasSubstr("need 0 < node < 8"));
  EXPECT_THAT(SplitBlock(Box(8, 6, 4), 2, 0, 3).status().message(),
              HasSubstr("block 2"));
  EXPECT_THAT(ReindexBlock(Box(8, 6, 4), 0, {1, 2, 2}).status().message(),
              HasSubstr("not a signed permutation"));
}

}  // namespace
}  // namespace dynderiv::grid
