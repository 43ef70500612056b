// The finned-body grid against its exact geometry: every face cell covered
// once, the interfaces matched, positive volumes, and each fin's walls the
// exact rectangle of the planform (chord × span at its roll angle, both
// sides); bad fins refused naming the field.
#include "solver/grid/finned_body_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/geometry/analytic_bodies.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/grid_quality.h"
#include "tests/solver/grid/patch_area.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

// The Army-Navy Basic Finner in calibers: a 10° cone 2.84 long on a
// cylinder to 10, four 1 × 1 fins ending at the base.
std::unique_ptr<geometry::BodyOfRevolution> BasicFinnerBody() {
  return *geometry::MakeConeCylinder({.diameter = 1.0,
                                      .nose_length_calibers = 2.84,
                                      .total_length_calibers = 10.0});
}

FinSet BasicFinnerFins(bool cross) {
  return {.count = 4,
          .cross = cross,
          .chord = 1.0,
          .span = 1.0,
          .trailing_edge_x = 10.0};
}

BodyGridOptions Options(bool half, int circumferential) {
  BodyGridOptions o;
  o.axial = 64;
  o.circumferential = circumferential;
  o.normal = 32;
  o.half_body = half;
  o.wall_spacing = 2e-3;
  o.growth_limit = 1.25;
  o.mach = 2.375;
  o.gamma = 1.4;
  return o;
}

struct FinCase {
  bool half;
  bool cross;
  int circumferential;
  int fin_walls;  // fin sides in the grid
};

class FinnedBodyGridTest : public ::testing::TestWithParam<FinCase> {};

TEST_P(FinnedBodyGridTest, FinsAreExactWallsOnMatchedCuts) {
  const FinCase c = GetParam();
  const auto body = BasicFinnerBody();
  auto grid = GenerateFinnedBodyGrid(*body, BasicFinnerFins(c.cross),
                                     Options(c.half, c.circumferential));
  ASSERT_TRUE(grid.ok()) << grid.status();
  for (auto& interface : grid->interfaces) {
    EXPECT_TRUE(CheckInterface(*grid, "interface", interface).ok());
  }
  for (const auto& face : FaceCoverage(*grid)) {
    for (int covered : face) ASSERT_EQ(covered, 1);
  }
  std::vector<BlockMetrics> metrics;
  for (const auto& b : grid->blocks) metrics.push_back(ComputeMetrics(b));
  const GridQuality quality = AssessQuality(*grid, metrics);
  EXPECT_EQ(quality.non_positive_volumes, 0);

  const std::vector<double> angles =
      geometry::FinRollAngles(BasicFinnerFins(c.cross));
  int fin_walls = 0;
  for (const BoundaryPatch& p : grid->patches) {
    if (p.kind != BoundaryKind::kWall || p.face == BlockFace::kKMin) continue;
    ++fin_walls;
    const StructuredBlock& b = grid->blocks[p.block];
    const NodeBox box = PatchBox(b, p);
    double x_lo = 1e300, x_hi = -1e300, r_lo = 1e300, r_hi = -1e300;
    for (int k = box.lo[2]; k <= box.hi[2]; ++k) {
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) {
        const Eigen::Vector3d q = b.Point(i, box.lo[1], k);
        const double r = std::hypot(q.y(), q.z());
        x_lo = std::min(x_lo, q.x());
        x_hi = std::max(x_hi, q.x());
        r_lo = std::min(r_lo, r);
        r_hi = std::max(r_hi, r);
        // On a fin's plane: its roll angle is one of the fins'.
        double off = 1e300;
        const double phi = std::atan2(q.y(), q.z());
        for (double a : angles) {
          off = std::min(
              off, std::abs(std::remainder(phi - a, 2 * std::numbers::pi)));
        }
        EXPECT_LT(off * r, 1e-12) << "node " << i << ", " << k;
      }
    }
    EXPECT_NEAR(testing::PatchArea(*grid, p), 1.0, 1e-10);
    EXPECT_NEAR(x_lo, 9.0, 1e-12);
    EXPECT_NEAR(x_hi, 10.0, 1e-12);
    EXPECT_NEAR(r_lo, 0.5, 1e-12);
    EXPECT_NEAR(r_hi, 1.5, 1e-12);
  }
  EXPECT_EQ(fin_walls, c.fin_walls);
}

INSTANTIATE_TEST_SUITE_P(
    Arrangements, FinnedBodyGridTest,
    ::testing::Values(
        // Half body "+": the fins at 0 and π on the symmetry planes (one
        // side each), the one at π/2 inside (two sides).
        FinCase{true, false, 24, 4},
        // Half body "×": π/4 and 3π/4, both inside.
        FinCase{true, true, 24, 4},
        // Full body "+": 0 on the seam, π/2, π, 3π/2 inside.
        FinCase{false, false, 32, 8}, FinCase{false, true, 32, 8}),
    [](const auto& info) {
      return std::string(info.param.half ? "Half" : "Full") +
             (info.param.cross ? "Cross" : "Plus");
    });

TEST(FinnedBodyGridTest, RefusesBadFinsNamingTheField) {
  const auto body = BasicFinnerBody();
  const auto refused = [&](FinSet fins, BodyGridOptions o) {
    return std::string(
        GenerateFinnedBodyGrid(*body, fins, o).status().message());
  };
  FinSet fins = BasicFinnerFins(false);
  fins.count = 5;
  EXPECT_THAT((refused(fins, Options(true, 24))),
              HasSubstr("fins.count = 5: must be 3, 4, 6 or 8"));
  fins = BasicFinnerFins(false);
  fins.span = 0.0;
  EXPECT_THAT((refused(fins, Options(true, 24))), HasSubstr("fins.span = 0"));
  fins = BasicFinnerFins(false);
  fins.trailing_edge_x = 10.5;
  EXPECT_THAT((refused(fins, Options(true, 24))), HasSubstr("behind the base"));
  fins = BasicFinnerFins(false);
  fins.chord = 8.0;  // from x = 2 on the cone
  EXPECT_THAT((refused(fins, Options(true, 24))),
              HasSubstr("cylindrical part"));
  EXPECT_THAT((refused(BasicFinnerFins(false), Options(true, 26))),
              HasSubstr("grid.circumferential = 26"));
  EXPECT_THAT((refused(BasicFinnerFins(true), Options(false, 36))),
              HasSubstr("multiple of 8"));
  BodyGridOptions smoothed = Options(true, 24);
  smoothed.smoothing_iterations = 10;
  EXPECT_THAT((refused(BasicFinnerFins(false), smoothed)),
              HasSubstr("grid.smoothing_iterations = 10"));
}

}  // namespace
}  // namespace dynderiv::grid
