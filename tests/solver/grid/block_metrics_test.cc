// Metrics against exact geometry: unit and affinely mapped hexahedra, and
// the divergence theorem on a distorted block.
#include "solver/grid/block_metrics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "solver/grid/grid_quality.h"

namespace dynderiv::grid {
namespace {

StructuredBlock Lattice(int n, const Eigen::Matrix3d& map,
                        double jitter = 0.0) {
  StructuredBlock b(n + 1, n + 2, n + 3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int k = 0; k < b.nk(); ++k) {
    for (int j = 0; j < b.nj(); ++j) {
      for (int i = 0; i < b.ni(); ++i) {
        Eigen::Vector3d p(i, j, k);
        if (jitter > 0.0 && i > 0 && j > 0 && k > 0 && i + 1 < b.ni() &&
            j + 1 < b.nj() && k + 1 < b.nk()) {
          p += Eigen::Vector3d(u(rng), u(rng), u(rng));
        }
        b.SetPoint(i, j, k, map * p + Eigen::Vector3d(100.0, -50.0, 7.0));
      }
    }
  }
  return b;
}

TEST(BlockMetricsTest, UnitLattice) {
  const BlockMetrics m =
      ComputeMetrics(Lattice(3, Eigen::Matrix3d::Identity()));
  for (double v : m.volume) EXPECT_NEAR(v, 1.0, 1e-13);
  for (const auto& s : m.i_face_area) {
    EXPECT_TRUE(s.isApprox(Eigen::Vector3d::UnitX(), 1e-14));
  }
  for (const auto& s : m.j_face_area) {
    EXPECT_TRUE(s.isApprox(Eigen::Vector3d::UnitY(), 1e-14));
  }
  for (const auto& s : m.k_face_area) {
    EXPECT_TRUE(s.isApprox(Eigen::Vector3d::UnitZ(), 1e-14));
  }
  EXPECT_TRUE(m.cell_centre[m.Cell(1, 2, 0)].isApprox(
      Eigen::Vector3d(101.5, -47.5, 7.5), 1e-15));
}

// Under a linear map A, volumes scale by det A and area vectors by
// det(A)·A^{-T}: exact for the trilinear cell.
TEST(BlockMetricsTest, AffineMapScalesExactly) {
  Eigen::Matrix3d a;
  a << 2.0, 0.3, -0.1, 0.2, 1.5, 0.4, -0.3, 0.1, 0.8;
  const BlockMetrics m = ComputeMetrics(Lattice(3, a));
  const Eigen::Matrix3d cof = a.determinant() * a.inverse().transpose();
  for (double v : m.volume) EXPECT_NEAR(v, a.determinant(), 1e-12);
  for (const auto& s : m.i_face_area) {
    EXPECT_TRUE(s.isApprox(cof.col(0), 1e-12));
  }
  for (const auto& s : m.k_face_area) {
    EXPECT_TRUE(s.isApprox(cof.col(2), 1e-12));
  }
}

// A randomly distorted block: every cell closes to round-off, and the sum of
// the cell volumes equals the block volume from its boundary faces alone.
TEST(BlockMetricsTest, DistortedCellsCloseAndVolumesAddUp) {
  const StructuredBlock b = Lattice(6, Eigen::Matrix3d::Identity(), 0.3);
  const BlockMetrics m = ComputeMetrics(b);
  StructuredGrid grid;
  grid.blocks = {b};
  const GridQuality q = AssessQuality(grid, {m});
  EXPECT_LT(q.max_closure_error, 1e-15);
  EXPECT_EQ(q.non_positive_volumes, 0);
  double boundary = 0.0;
  for (int k = 0; k < m.ck; ++k) {
    for (int j = 0; j < m.cj; ++j) {
      boundary += m.i_face_area[m.IFace(m.ci, j, k)].dot(
                      m.i_face_centre[m.IFace(m.ci, j, k)]) -
                  m.i_face_area[m.IFace(0, j, k)].dot(
                      m.i_face_centre[m.IFace(0, j, k)]);
    }
  }
  for (int k = 0; k < m.ck; ++k) {
    for (int i = 0; i < m.ci; ++i) {
      boundary += m.j_face_area[m.JFace(i, m.cj, k)].dot(
                      m.j_face_centre[m.JFace(i, m.cj, k)]) -
                  m.j_face_area[m.JFace(i, 0, k)].dot(
                      m.j_face_centre[m.JFace(i, 0, k)]);
    }
  }
  for (int j = 0; j < m.cj; ++j) {
    for (int i = 0; i < m.ci; ++i) {
      boundary += m.k_face_area[m.KFace(i, j, m.ck)].dot(
                      m.k_face_centre[m.KFace(i, j, m.ck)]) -
                  m.k_face_area[m.KFace(i, j, 0)].dot(
                      m.k_face_centre[m.KFace(i, j, 0)]);
    }
  }
  EXPECT_NEAR(q.total_volume, boundary / 3.0, 1e-9);
  EXPECT_NEAR(q.total_volume, 6.0 * 7.0 * 8.0, 1e-9);
}

TEST(GridQualityTest, LeftHandedBlockIsReported) {
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(1, 1) = -1.0;
  StructuredGrid grid;
  grid.blocks = {Lattice(2, mirror)};
  const GridQuality q = AssessQuality(grid, {ComputeMetrics(grid.blocks[0])});
  EXPECT_EQ(q.non_positive_volumes, q.cells);
  const absl::Status s = CheckPositiveVolumes(q);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(s.message().find("left-handed"), std::string::npos);
}

TEST(GridQualityTest, StretchedLatticeReportsAspectAndGrowth) {
  // Spacing in k doubles cell to cell; cells are 1 × 1 × 2^k.
  StructuredBlock b(3, 3, 5);
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i)
        b.SetPoint(i, j, k, {1.0 * i, 1.0 * j, (1 << k) - 1.0});
    }
  }
  StructuredGrid grid;
  grid.blocks = {b};
  const GridQuality q = AssessQuality(grid, {ComputeMetrics(b)});
  EXPECT_NEAR(q.max_growth_ratio, 2.0, 1e-14);
  EXPECT_NEAR(q.max_aspect_ratio, 8.0, 1e-14);
  EXPECT_NEAR(q.min_orthogonality_deg, 90.0, 1e-12);
  EXPECT_NEAR(q.min_volume, 1.0, 1e-14);
  EXPECT_NEAR(q.max_volume, 8.0, 1e-14);
}

}  // namespace
}  // namespace dynderiv::grid
