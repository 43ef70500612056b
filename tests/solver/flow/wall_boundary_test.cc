// The slip wall's ghost state: velocity mirrored in the wall's frame, and
// the pressure carrying the normal momentum balance of an accelerating
// wall, ∂p/∂n = −ρ·a·n (n out of the fluid).
#include <gtest/gtest.h>

#include <set>

#include "solver/flow/boundary_conditions.h"
#include "solver/flow/flow_block.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

TEST(WallBoundaryTest, MirrorInTheWallFrameAndAccelerationPressure) {
  std::vector<grid::BoundaryPatch> patches = testing::OpenBoxPatches();
  patches[4].kind =
      grid::BoundaryKind::kWall;  // k_min, the plane z = 0; fluid above
  FlowBlock block(testing::DistortedBox(6, 5, 4), patches,
                  Eigen::Vector3d::Zero());
  RigidPose pose;
  pose.velocity = Eigen::Vector3d(0.1, 0.0, 0.3);       // into the fluid
  pose.acceleration = Eigen::Vector3d(0.0, 0.2, -2.0);  // away from it
  block.SetPose(pose);
  const IdealGas gas{1.4};
  const Primitive inside = {1.3, 0.8, 0.1, -0.2, 0.5};
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    const Conservative q = gas.ToConservative(inside);
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  std::vector<grid::BoundaryKind> kinds;
  std::vector<std::vector<BoundaryRow>> rows;
  for (const auto& patch : block.patches()) {
    kinds.push_back(patch.kind);
    rows.push_back(BoundaryRows(block, patch));
  }
  ApplyBoundaryConditions(block, gas, FreestreamState(2, 1.4, 0, 0), kinds,
                          rows, u);
  for (const BoundaryRow& row : rows[4]) {
    const Primitive g = gas.ToPrimitive(u.data() + kVars * row.ghost[0]);
    // Normal relative velocity reversed: w − 0.3 → −(w − 0.3); tangential
    // components kept.
    EXPECT_NEAR(g[3] - 0.3, -(inside[3] - 0.3), 1e-14);
    EXPECT_NEAR(g[1], inside[1], 1e-14);
    EXPECT_NEAR(g[2], inside[2], 1e-14);
    EXPECT_EQ(g[0], inside[0]);
    // n out of the fluid is −z, a·n = +2: p_ghost = p − 2·d·ρ·(a·n).
    EXPECT_NEAR(g[4], inside[4] - 2.0 * row.depth[0] * inside[0] * 2.0, 1e-13);
    EXPECT_GT(row.depth[0], 0.0);
  }
}

// Two patches sharing a face over index ranges (a plate's leading edge:
// symmetry ahead of it, wall behind): their rows are the face's cells, each
// once, and the rows of each patch those of its range.
TEST(WallBoundaryTest, PatchesOverIndexRangesCoverTheirFaceOnce) {
  const grid::StructuredBlock box = testing::DistortedBox(6, 5, 4);
  grid::BoundaryPatch ahead{0, grid::BlockFace::kKMin,
                            grid::BoundaryKind::kSymmetry};
  ahead.end = {2, -1};  // i < 2, every j
  grid::BoundaryPatch plate{0, grid::BlockFace::kKMin,
                            grid::BoundaryKind::kWall};
  plate.begin = {2, 0};
  std::vector<grid::BoundaryPatch> patches = testing::OpenBoxPatches();
  patches.erase(patches.begin() + 4);  // the whole k_min patch
  patches.push_back(ahead);
  patches.push_back(plate);
  FlowBlock block(box, patches, Eigen::Vector3d::Zero());
  const std::vector<BoundaryRow> a = BoundaryRows(block, ahead);
  const std::vector<BoundaryRow> b = BoundaryRows(block, plate);
  EXPECT_EQ(a.size(), 2u * 5u);
  EXPECT_EQ(b.size(), 4u * 5u);
  std::set<int64_t> faces;
  for (const auto* rows : {&a, &b}) {
    for (const BoundaryRow& row : *rows) {
      EXPECT_EQ(row.d, 2);
      EXPECT_TRUE(faces.insert(row.face).second);
    }
  }
  EXPECT_EQ(faces.size(), 6u * 5u);
  const FaceSet& fk = block.Faces(2);
  for (const BoundaryRow& row : a) EXPECT_LT(row.face % fk.ni, 2);
  for (const BoundaryRow& row : b) EXPECT_GE(row.face % fk.ni, 2);
}

// The pressure outlet (i_max of the box, the outflow along +x): where the
// flow leaves subsonically the ghost carries p∞ and the inside density
// and velocity; where it leaves supersonically, the inside state whole. So
// a boundary layer's profile passes through it unchanged.
TEST(PressureOutletTest, ImposesFreestreamPressureOnlyWhereSubsonic) {
  std::vector<grid::BoundaryPatch> patches = testing::OpenBoxPatches();
  patches[1].kind = grid::BoundaryKind::kPressureOutlet;
  FlowBlock block(testing::DistortedBox(6, 5, 4), patches,
                  Eigen::Vector3d::Zero());
  block.SetPose(RigidPose());
  const IdealGas gas{1.4};
  const Primitive freestream = FreestreamState(0.5, 1.4, 0, 0);
  const std::vector<BoundaryRow> rows = BoundaryRows(block, patches[1]);
  ASSERT_FALSE(rows.empty());
  for (const double u_out : {0.3, 2.5}) {
    // Sound speed √(1.4·0.5/1.3) = 0.73: 0.3 leaves subsonically.
    const Primitive inside = {1.3, u_out, 0.05, -0.02, 0.5};
    const Conservative q = gas.ToConservative(inside);
    for (const BoundaryRow& row : rows) {
      double g0[kVars], g1[kVars];
      GhostStates(block, gas, freestream, grid::BoundaryKind::kPressureOutlet,
                  row, q.data(), q.data(), q.data(), q.data(), g0, g1);
      const Primitive g = gas.ToPrimitive(g0);
      EXPECT_NEAR(g[0], inside[0], 1e-14);
      for (int m = 1; m < 4; ++m) EXPECT_NEAR(g[m], inside[m], 1e-14);
      EXPECT_NEAR(g[4], u_out < 1.0 ? freestream[4] : inside[4], 1e-14)
          << "u = " << u_out;
      for (int m = 0; m < kVars; ++m) EXPECT_EQ(g1[m], g0[m]);
    }
  }
}

}  // namespace
}  // namespace dynderiv::flow
