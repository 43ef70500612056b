// Verification of the body-of-revolution generator: valid closed cells,
// exact axis, seam, symmetry and base planes, the requested wall spacing, and
// second-order convergence of the wetted area and the volume to the shapes'
// exact values.
#include "solver/grid/body_of_revolution_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "solver/geometry/analytic_bodies.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/grid_quality.h"
#include "solver/grid/outer_boundary.h"

namespace dynderiv::grid {
namespace {

using geometry::BodyOfRevolution;
using ::testing::HasSubstr;

struct Shape {
  const char* name;
  std::function<std::unique_ptr<BodyOfRevolution>()> make;
  double mach;
};

std::vector<Shape> Shapes() {
  return {
      {"sharp_cone",
       [] {
         return *geometry::MakeSharpCone(
             {.half_angle_deg = 10.0, .length = 3.0});
       },
       2.5},
      {"blunt_cone",
       [] {
         return *geometry::MakeBluntCone(
             {.half_angle_deg = 10.0, .nose_radius = 0.15, .base_radius = 0.5});
       },
       3.0},
      {"ogive_cylinder",
       [] {
         return *geometry::MakeOgiveCylinder({.diameter = 1.0,
                                              .nose_length_calibers = 3.0,
                                              .total_length_calibers = 5.0});
       },
       2.5},
  };
}

BodyGridOptions Options(double mach, int axial, int circumferential,
                        bool half) {
  BodyGridOptions o;
  o.axial = axial;
  o.circumferential = circumferential;
  o.normal = 40;
  o.half_body = half;
  o.wall_spacing = 2e-3;
  o.growth_limit = 1.2;
  o.mach = mach;
  o.gamma = 1.4;
  return o;
}

class BodyGridTest : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(BodyGridTest, CellsAreClosedAndPositiveAndBoundariesExact) {
  const Shape shape = Shapes()[std::get<0>(GetParam())];
  const bool half = std::get<1>(GetParam());
  const auto body = shape.make();
  const BodyGridOptions options = Options(shape.mach, 48, 24, half);
  auto grid = GenerateBodyOfRevolutionGrid(*body, options);
  ASSERT_TRUE(grid.ok()) << grid.status();
  ASSERT_EQ(grid->blocks.size(), 1u);
  const StructuredBlock& b = grid->blocks[0];
  ASSERT_EQ(b.ni(), 49);
  ASSERT_EQ(b.nj(), 25);
  ASSERT_EQ(b.nk(), 41);
  const BlockMetrics m = ComputeMetrics(b);
  const GridQuality q = AssessQuality(*grid, {m});
  EXPECT_EQ(q.non_positive_volumes, 0) << shape.name;
  EXPECT_TRUE(CheckPositiveVolumes(q).ok());
  EXPECT_LT(q.max_closure_error, 1e-14) << shape.name;
  EXPECT_GT(q.min_orthogonality_deg, 10.0) << shape.name;
  // The axis faces, and only they, have exactly zero area.
  EXPECT_EQ(q.degenerate_faces, int64_t{m.cj} * m.ck);
  for (int k = 0; k < m.ck; ++k) {
    for (int j = 0; j < m.cj; ++j) {
      EXPECT_EQ(m.i_face_area[m.IFace(0, j, k)], Eigen::Vector3d::Zero());
    }
  }
  for (int k = 0; k < b.nk(); ++k) {
    for (int j = 0; j < b.nj(); ++j) {
      // Axis, base plane.
      EXPECT_EQ(b.y()[b.Index(0, j, k)], 0.0);
      EXPECT_EQ(b.z()[b.Index(0, j, k)], 0.0);
      EXPECT_EQ(b.x()[b.Index(b.ni() - 1, j, k)], body->BaseX());
    }
    for (int i = 0; i < b.ni(); ++i) {
      const int64_t first = b.Index(i, 0, k), last = b.Index(i, b.nj() - 1, k);
      if (half) {
        // Symmetry planes exactly at y = 0; mirror-exact about z = 0.
        EXPECT_EQ(b.y()[first], 0.0);
        EXPECT_EQ(b.y()[last], 0.0);
        for (int j = 0; j < b.nj(); ++j) {
          const int64_t n = b.Index(i, j, k),
                        mirror = b.Index(i, b.nj() - 1 - j, k);
          ASSERT_EQ(b.y()[n], b.y()[mirror]);
          ASSERT_EQ(b.z()[n], -b.z()[mirror]);
        }
      } else {
        // The periodic seam: the same nodes, bit for bit.
        EXPECT_EQ(b.x()[first], b.x()[last]);
        EXPECT_EQ(std::signbit(b.y()[first]), std::signbit(b.y()[last]));
        EXPECT_EQ(b.y()[first], b.y()[last]);
        EXPECT_EQ(b.z()[first], b.z()[last]);
      }
    }
  }
  EXPECT_EQ(grid->patches.size(), 6u);
  EXPECT_EQ(grid->patches[0].kind, grid::BoundaryKind::kAxis);
  EXPECT_EQ(grid->patches[2].kind, half ? grid::BoundaryKind::kSymmetry
                                        : grid::BoundaryKind::kPeriodic);
  EXPECT_EQ(grid->patches[4].kind, grid::BoundaryKind::kWall);
}

TEST_P(BodyGridTest, WallSpacingAndGrowthAreAsRequested) {
  const Shape shape = Shapes()[std::get<0>(GetParam())];
  const auto body = shape.make();
  const BodyGridOptions options =
      Options(shape.mach, 32, 16, std::get<1>(GetParam()));
  auto grid = GenerateBodyOfRevolutionGrid(*body, options);
  ASSERT_TRUE(grid.ok()) << grid.status();
  const StructuredBlock& b = grid->blocks[0];
  for (int j = 0; j < b.nj(); j += 5) {
    for (int i = 0; i < b.ni(); ++i) {
      double previous = (b.Point(i, j, 1) - b.Point(i, j, 0)).norm();
      // Exact along the curved grid line; its chord is shorter by < 1e-4.
      EXPECT_NEAR(previous, options.wall_spacing, 1e-4 * options.wall_spacing)
          << shape.name << " i=" << i;
      for (int k = 1; k + 1 < b.nk(); ++k) {
        const double next = (b.Point(i, j, k + 1) - b.Point(i, j, k)).norm();
        EXPECT_LE(next / previous, options.growth_limit * (1 + 1e-9))
            << shape.name << " i=" << i << " k=" << k;
        EXPECT_GE(next / previous, 1.0);
        previous = next;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, BodyGridTest,
                         ::testing::Combine(::testing::Values(0, 1, 2),
                                            ::testing::Bool()));

// Σ|S| over the wall faces (doubled for a half body) and Σ V against the
// exact wetted area and the exact volume between the outer boundary and the
// body. Refining i and j by 2 must cut both errors by about 4.
TEST(BodyGridConvergenceTest, AreaAndVolumeConvergeAtSecondOrder) {
  for (const Shape& shape : Shapes()) {
    const auto body = shape.make();
    double area_error[3], volume_error[3];
    for (int level = 0; level < 3; ++level) {
      const int scale = 1 << level;
      const BodyGridOptions options =
          Options(shape.mach, 16 * scale, 8 * scale, true);
      auto grid = GenerateBodyOfRevolutionGrid(*body, options);
      ASSERT_TRUE(grid.ok()) << grid.status();
      const BlockMetrics m = ComputeMetrics(grid->blocks[0]);
      double area = 0.0, volume = 0.0;
      for (int j = 0; j < m.cj; ++j) {
        for (int i = 0; i < m.ci; ++i) {
          area += m.k_face_area[m.KFace(i, j, 0)].norm();
        }
      }
      for (double v : m.volume) volume += v;
      // The outer boundary the generator builds (same request).
      OuterBoundaryRequest request;
      request.mach = options.mach;
      request.gamma = options.gamma;
      request.min_front_gap = 2.0 * options.normal * options.wall_spacing;
      auto outer = MakeOuterBoundary(*body, request);
      ASSERT_TRUE(outer.ok());
      area_error[level] =
          std::abs(2.0 * area - body->WettedArea()) / body->WettedArea();
      const double exact = (*outer)->Volume() - body->Volume();
      volume_error[level] = std::abs(2.0 * volume - exact) / exact;
    }
    for (int level = 1; level < 3; ++level) {
      const double area_ratio = area_error[level - 1] / area_error[level];
      const double volume_ratio = volume_error[level - 1] / volume_error[level];
      EXPECT_GT(area_ratio, 3.4) << shape.name << " level " << level;
      EXPECT_LT(area_ratio, 4.6) << shape.name << " level " << level;
      EXPECT_GT(volume_ratio, 3.4) << shape.name << " level " << level;
      EXPECT_LT(volume_ratio, 4.6) << shape.name << " level " << level;
    }
    EXPECT_LT(area_error[2], 2e-3) << shape.name;
    EXPECT_LT(volume_error[2], 2e-3) << shape.name;
  }
}

TEST(BodyGridTest, SubsonicFreestreamIsRejected) {
  const auto body = Shapes()[1].make();
  auto grid = GenerateBodyOfRevolutionGrid(*body, Options(0.8, 16, 8, true));
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(grid.status().message(), HasSubstr("flow.mach = 0.8"));
  EXPECT_THAT(grid.status().message(), HasSubstr("wake grid"));
}

TEST(BodyGridTest, SmoothingKeepsTheGridValidAndTheWallSpacing) {
  const auto body = Shapes()[1].make();
  BodyGridOptions options = Options(3.0, 48, 16, true);
  auto algebraic = GenerateBodyOfRevolutionGrid(*body, options);
  options.smoothing_iterations = 200;
  auto smoothed = GenerateBodyOfRevolutionGrid(*body, options);
  ASSERT_TRUE(algebraic.ok() && smoothed.ok()) << smoothed.status();
  const StructuredBlock &a = algebraic->blocks[0], &s = smoothed->blocks[0];
  const GridQuality q = AssessQuality(*smoothed, {ComputeMetrics(s)});
  EXPECT_EQ(q.non_positive_volumes, 0);
  double moved = 0.0;
  for (int i = 0; i < s.ni(); ++i) {
    // Boundaries stay; the first spacing stays; the interior moves.
    EXPECT_EQ(s.Point(i, 3, 0), a.Point(i, 3, 0));
    EXPECT_EQ(s.Point(i, 3, s.nk() - 1), a.Point(i, 3, a.nk() - 1));
    EXPECT_NEAR((s.Point(i, 3, 1) - s.Point(i, 3, 0)).norm(),
                options.wall_spacing, 2e-3 * options.wall_spacing);
    moved = std::max(
        moved, (s.Point(i, 3, s.nk() / 2) - a.Point(i, 3, a.nk() / 2)).norm());
  }
  EXPECT_GT(moved, 1e-3);
}

}  // namespace
}  // namespace dynderiv::grid
