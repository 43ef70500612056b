// A grid that comes from a Plot3D file (the user's mesh generator) runs the
// flow solver exactly as the generated one: the same grid written and read
// back, half and full body, in geometry units other than Lref, gives the
// same steady loads (and a loaded half body is known as one, so its loads
// are doubled too).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "absl/strings/match.h"
#include "absl/strings/str_format.h"
#include "solver/grid/block_split.h"
#include "solver/grid/cgns_file.h"
#include "solver/grid/plot3d.h"
#include "solver/grid/wall_cell_height.h"
#include "solver/run/case_run.h"
#include "solver/run/steady_run.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"
#include "solver/theory/flat_plate_friction.h"
#include "tests/support/cli_run.h"

namespace dynderiv::run {
namespace {

const char* FaceKey(grid::BlockFace f) {
  static const char* keys[] = {"I_MIN", "I_MAX", "J_MIN",
                               "J_MAX", "K_MIN", "K_MAX"};
  return keys[static_cast<int>(f)];
}

// The boundary conditions of a grid as grid.boundaries.
std::string PatchesJson(const grid::StructuredGrid& grid) {
  std::string patches;
  for (const grid::BoundaryPatch& p : grid.patches) {
    std::string range;
    if (p.begin != std::array<int, 2>{0, 0} ||
        p.end != std::array<int, 2>{-1, -1}) {
      range = absl::StrFormat(
          R"(, "range": {"begin1": %d, "end1": %d, "begin2": %d, "end2": %d})",
          p.begin[0], std::max(p.end[0], 0), p.begin[1], std::max(p.end[1], 0));
    }
    patches +=
        absl::StrFormat(R"(%s{"block": %d, "face": "%s", "kind": "%s"%s})",
                        patches.empty() ? "" : ", ", p.block, FaceKey(p.face),
                        grid::BoundaryKindName(p.kind), range);
  }
  return patches;
}

v1::CaseSpec Parse(const std::string& json) {
  auto spec = spec::ParseCaseJson(json, "loaded grid");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return spec.ok() ? *spec : v1::CaseSpec();
}

void ExpectSameLoads(bool half) {
  // Diameter 2: the grid is in units where Lref = 2.
  const std::string common = R"("flow": {"mach": 2.5, "alpha_deg": 3},
      "reference": {"moment_center": {"x": 6}},
      "numerics": {"cfl": 10, "steady_residual_drop": 4,
                   "steady_max_iterations": 400})";
  const v1::CaseSpec generated = Parse(absl::StrFormat(
      R"({"name": "generated",
          "geometry": {"ogive_cylinder": {"diameter": 2,
              "nose_length_calibers": 3, "total_length_calibers": 5}},
          "grid": {"axial": 16, "circumferential": %d, "normal": 24,
                   "half_body": %s, "wall_spacing": 0.02,
                   "growth_limit": 1.25}, %s})",
      half ? 8 : 16, half ? "true" : "false", common));
  auto a = spec::ResolveCase(generated, spec::ResolveOptions());
  ASSERT_TRUE(a.ok()) << a.status();
  const auto file = testing::Scratch(half ? "half.xyz" : "full.xyz");
  ASSERT_TRUE(grid::WritePlot3d(a->flow.geometry_units_grid.blocks,
                                file.string(), grid::Plot3dFormat::kBinary)
                  .ok());
  const std::string patches = PatchesJson(a->flow.grid.grid);
  const v1::CaseSpec loaded = Parse(absl::StrFormat(
      R"({"name": "loaded", "grid": {"plot3d_file": "%s",
          "boundaries": [%s]}, "reference": {"length": 2,
          "moment_center": {"x": 6}},
          "flow": {"mach": 2.5, "alpha_deg": 3},
          "numerics": {"cfl": 10, "steady_residual_drop": 4,
                       "steady_max_iterations": 400}})",
      file.string(), patches));
  auto b = spec::ResolveCase(loaded, spec::ResolveOptions());
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(b->flow.reference.half_body, half);
  EXPECT_DOUBLE_EQ(b->flow.reference_length, 2.0);
  EXPECT_DOUBLE_EQ(b->flow.reference.area, a->flow.reference.area);
  auto ra = RunSteady(a->flow);
  auto rb = RunSteady(b->flow);
  ASSERT_TRUE(ra.ok()) << ra.status();
  ASSERT_TRUE(rb.ok()) << rb.status();
  const loads::Coefficients& ca = ra->coefficients;
  const loads::Coefficients& cb = rb->coefficients;
  // The same grid to the last bit (binary Plot3D), the same solver: the
  // loads agree to round-off.
  ASSERT_GT(std::abs(ca.CN), 0.05);
  EXPECT_NEAR(cb.CN, ca.CN, 1e-12);
  EXPECT_NEAR(cb.CA, ca.CA, 1e-12);
  EXPECT_NEAR(cb.Cm, ca.Cm, 1e-12);
  EXPECT_NEAR(cb.CL, ca.CL, 1e-12);
}

// A viscous case on a loaded grid has its y⁺ checked from the wall cells
// before it runs, with the thresholds of a generated grid: the heights are
// the generator's wall spacing, and the estimate is the one the generated
// grid's check makes from grid.wall_spacing.
TEST(LoadedGridTest, ViscousCaseChecksTheLoadedWallSpacing) {
  const double spacing = 0.002;  // in Lref
  const v1::CaseSpec generated = Parse(absl::StrFormat(
      R"({"name": "generated",
          "geometry": {"ogive_cylinder": {"diameter": 2,
              "nose_length_calibers": 3, "total_length_calibers": 5}},
          "grid": {"axial": 16, "circumferential": 8, "normal": 32,
                   "half_body": true, "wall_spacing": %g,
                   "growth_limit": 1.25}, "flow": {"mach": 2.5}})",
      spacing));
  auto a = spec::ResolveCase(generated, spec::ResolveOptions());
  ASSERT_TRUE(a.ok()) << a.status();
  const grid::WallCellHeight h =
      grid::LargestWallCellHeight(a->flow.geometry_units_grid);
  ASSERT_EQ(h.wall_faces, 16 * 8);
  // On the convex body a wall cell is a little higher than its wall face
  // is wide: V/S = Δn (1 + Δn/(2R)) at most.
  EXPECT_NEAR(h.max / 2.0, spacing, 0.02 * spacing);
  const auto file = testing::Scratch("viscous.xyz");
  ASSERT_TRUE(grid::WritePlot3d(a->flow.geometry_units_grid.blocks,
                                file.string(), grid::Plot3dFormat::kBinary)
                  .ok());
  auto loaded = [&](double y_plus) {
    // The Reynolds number that puts the estimated y⁺ at `y_plus`:
    // y⁺ is proportional to Re^0.9 for the turbulent estimate, so two
    // fixed-point steps land within a percent.
    double re = 1e6;
    for (int n = 0; n < 20; ++n) {
      re *= std::pow(y_plus / theory::YPlusOfWallSpacing(h.max / 2.0, re, true),
                     1.1);
    }
    return Parse(absl::StrFormat(
        R"({"name": "loaded", "grid": {"plot3d_file": "%s",
            "boundaries": [%s]},
            "reference": {"length": 2},
            "flow": {"mach": 2.5, "model": "RANS_SA", "reynolds": %.17g}})",
        file.string(), PatchesJson(a->flow.grid.grid), re));
  };
  auto fine = spec::ResolveCase(loaded(0.5), spec::ResolveOptions());
  ASSERT_TRUE(fine.ok()) << fine.status();
  EXPECT_TRUE(fine->plan.warnings.empty());

  auto coarse = spec::ResolveCase(loaded(5.0), spec::ResolveOptions());
  ASSERT_TRUE(coarse.ok()) << coarse.status();
  ASSERT_EQ(coarse->plan.warnings.size(), 1u);
  EXPECT_THAT(coarse->plan.warnings[0],
              ::testing::HasSubstr("estimated first-cell y+ of 5 at"));

  auto refused = spec::ResolveCase(loaded(60.0), spec::ResolveOptions());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.status().message(),
              ::testing::AllOf(::testing::HasSubstr("grid.plot3d_file"),
                               ::testing::HasSubstr("y+ of 60"),
                               ::testing::HasSubstr("y+ <= 30")));
}

TEST(LoadedGridTest, HalfBodyFromPlot3dGivesTheGeneratedLoads) {
  ExpectSameLoads(true);
}

TEST(LoadedGridTest, FullBodyFromPlot3dGivesTheGeneratedLoads) {
  ExpectSameLoads(false);
}

// A body grid cut into four blocks: along the body, across the periodic
// seam, through the layer of cells at the wall; one block reindexed.
grid::StructuredGrid FourBlocks(grid::StructuredGrid g) {
  const int nodes_i = g.blocks[0].ni();
  g = *grid::SplitBlock(g, 0, 0, nodes_i / 2);
  g = *grid::SplitBlock(g, 0, 1, 5);  // the seam becomes an interface
  g = *grid::SplitBlock(g, 1, 2, 6);
  return *grid::ReindexBlock(g, 2, {2, -1, 3});
}

// A multi-block Plot3D file: the same body grid cut into four blocks (along
// the body, across the periodic seam, through the layer of cells at the
// wall), one of them reindexed, with its boundary conditions and no word
// of its interfaces: the coincident faces are found, and the steady loads
// and a forced-pitch history are the single block's.
TEST(LoadedGridTest, SplitPlot3dGridGivesTheSingleBlockLoads) {
  const std::string common = R"("flow": {"mach": 2.5},
      "motion": {"pitch": {"amplitude_deg": 1.0, "reduced_frequency": 0.2,
                           "mean_deg": 3.0}},
      "numerics": {"cfl": 10, "steady_residual_drop": 10,
                   "steady_max_iterations": 3000, "steps_per_cycle": 16,
                   "max_inner_iterations": 200, "inner_residual_drop": 8,
                   "inner_load_tolerance": 0},
      "identification": {"min_cycles": 1, "max_cycles": 1})";
  const v1::CaseSpec generated = Parse(absl::StrFormat(
      R"({"name": "generated",
          "geometry": {"ogive_cylinder": {"diameter": 2,
              "nose_length_calibers": 3, "total_length_calibers": 5}},
          "grid": {"axial": 16, "circumferential": 12, "normal": 20,
                   "wall_spacing": 0.02, "growth_limit": 1.25},
          "reference": {"moment_center": {"x": 6}}, %s})",
      common));
  auto a = spec::ResolveCase(generated, spec::ResolveOptions());
  ASSERT_TRUE(a.ok()) << a.status();
  const grid::StructuredGrid g = FourBlocks(a->flow.geometry_units_grid);
  ASSERT_EQ(g.blocks.size(), 4u);
  const auto file = testing::Scratch("split.xyz");
  ASSERT_TRUE(
      grid::WritePlot3d(g.blocks, file.string(), grid::Plot3dFormat::kBinary)
          .ok());
  const v1::CaseSpec loaded = Parse(absl::StrFormat(
      R"({"name": "loaded", "grid": {"plot3d_file": "%s",
          "boundaries": [%s]}, "reference": {"length": 2,
          "moment_center": {"x": 6}}, %s})",
      file.string(), PatchesJson(g), common));
  auto b = spec::ResolveCase(loaded, spec::ResolveOptions());
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(b->flow.grid.grid.interfaces.size(), g.interfaces.size());

  // The steady start at α = 3°: converged 10 orders on both grids.
  auto sa = RunSteady(a->flow);
  auto sb = RunSteady(b->flow);
  ASSERT_TRUE(sa.ok()) << sa.status();
  ASSERT_TRUE(sb.ok()) << sb.status();
  ASSERT_EQ(sb->fields.size(), 4u);
  EXPECT_EQ(sb->fields[2].density.size(), size_t(g.blocks[2].CellCount()));

  // Every step's inner iterations converge 8 orders on both grids, so the
  // histories agree to about that.
  auto ua = RunCase(a->flow, a->plan, RunControls());
  auto ub = RunCase(b->flow, b->plan, RunControls());
  ASSERT_TRUE(ua.ok()) << ua.status();
  ASSERT_TRUE(ub.ok()) << ub.status();
  const std::vector<double>& cm_a = ua->history.Channel("Cm");
  const std::vector<double>& cm_b = ub->history.Channel("Cm");
  ASSERT_EQ(cm_a.size(), cm_b.size());
  ASSERT_GE(cm_a.size(), 16u);
  ASSERT_GT(std::abs(cm_a[0]), 0.05);
  EXPECT_NEAR(cm_b[0], cm_a[0], 1e-8);  // the steady start
  const std::vector<double>& cn_a = ua->history.Channel("CN");
  const std::vector<double>& cn_b = ub->history.Channel("CN");
  EXPECT_NEAR(cn_b[0], cn_a[0], 1e-8);
  double worst = 0.0, scale = 0.0;
  for (size_t n = 0; n < cm_a.size(); ++n) {
    worst = std::max(worst, std::abs(cm_b[n] - cm_a[n]));
    scale = std::max(scale, std::abs(cm_a[n]));
  }
  EXPECT_LT(worst, 1e-6 * scale);
}

// Viscous flow across interfaces: a laminar steady ogive at Mach 2.5 on a
// split grid gives the single block's loads, friction and y⁺ (the interface
// fluxes take the donors' gradients and centres). Cut along the body, one
// half reindexed, on the case defaults (Newton–Krylov); cut through the
// wall layer, line-implicit at CFL 5: lagged across the wall-normal lines,
// the block-Jacobi iteration stalls at the default CFL 20
// (docs/multi_block.md), and the run warns of it.
TEST(LoadedGridTest, SplitLaminarGridGivesTheSingleBlockLoads) {
  struct Split {
    const char* what;
    const char* numerics;
    std::function<grid::StructuredGrid(grid::StructuredGrid)> cut;
    bool warned;
  };
  const Split splits[] = {
      {"along the body", "",
       [](grid::StructuredGrid g) {
         g = *grid::SplitBlock(g, 0, 0, g.blocks[0].ni() / 2);
         return *grid::ReindexBlock(g, 1, {2, -1, 3});
       },
       false},
      {"through the wall layer",
       R"(, "inner_solver": "line_implicit", "cfl": 5)",
       [](grid::StructuredGrid g) { return *grid::SplitBlock(g, 0, 2, 6); },
       true},
  };
  for (const Split& split : splits) {
    const std::string common = absl::StrFormat(
        R"("flow": {"mach": 2.5, "alpha_deg": 3, "model": "LAMINAR",
                    "reynolds": 20000},
           "numerics": {"steady_residual_drop": 9,
                        "steady_max_iterations": 3000%s})",
        split.numerics);
    const v1::CaseSpec generated = Parse(absl::StrFormat(
        R"({"name": "generated",
            "geometry": {"ogive_cylinder": {"diameter": 2,
                "nose_length_calibers": 3, "total_length_calibers": 5}},
            "grid": {"axial": 16, "circumferential": 12, "normal": 24,
                     "wall_spacing": 0.005, "growth_limit": 1.3},
            "reference": {"moment_center": {"x": 6}}, %s})",
        common));
    auto a = spec::ResolveCase(generated, spec::ResolveOptions());
    ASSERT_TRUE(a.ok()) << a.status();
    const grid::StructuredGrid g = split.cut(a->flow.geometry_units_grid);
    ASSERT_EQ(g.blocks.size(), 2u);
    const auto file = testing::Scratch("laminar_split.xyz");
    ASSERT_TRUE(
        grid::WritePlot3d(g.blocks, file.string(), grid::Plot3dFormat::kBinary)
            .ok());
    auto b = spec::ResolveCase(
        Parse(absl::StrFormat(
            R"({"name": "loaded", "grid": {"plot3d_file": "%s",
                "boundaries": [%s]}, "reference": {"length": 2,
                "moment_center": {"x": 6}}, %s})",
            file.string(), PatchesJson(g), common)),
        spec::ResolveOptions());
    ASSERT_TRUE(b.ok()) << b.status();
    bool warned = false;
    for (const std::string& w : b->plan.warnings) {
      warned = warned || absl::StrContains(w, "wall-normal lines");
    }
    EXPECT_EQ(warned, split.warned) << split.what;
    auto one = RunSteady(a->flow);
    auto two = RunSteady(b->flow);
    ASSERT_TRUE(one.ok()) << one.status();
    ASSERT_TRUE(two.ok()) << two.status();
    std::printf(
        "laminar ogive cut %s, %d cells: %d iterations on one block, "
        "%d on two\n",
        split.what, int(a->flow.grid.grid.CellCount()),
        one->convergence.iterations, two->convergence.iterations);
    ASSERT_TRUE(one->convergence.converged) << split.what;
    ASSERT_TRUE(two->convergence.converged) << split.what;
    ASSERT_TRUE(one->viscous_coefficients && two->viscous_coefficients);
    // Friction is a large part of the axial force here: a wrong interface
    // gradient would show.
    ASSERT_GT(std::abs(one->viscous_coefficients->CA),
              0.1 * std::abs(one->coefficients.CA));
    for (const auto& [x, y] :
         {std::pair{one->coefficients.CN, two->coefficients.CN},
          std::pair{one->coefficients.CA, two->coefficients.CA},
          std::pair{one->coefficients.Cm, two->coefficients.Cm},
          std::pair{one->viscous_coefficients->CA,
                    two->viscous_coefficients->CA},
          std::pair{one->viscous_coefficients->CN,
                    two->viscous_coefficients->CN}}) {
      EXPECT_NEAR(y, x, 1e-7 * std::max(1.0, std::abs(x))) << split.what;
    }
    ASSERT_TRUE(one->y_plus && two->y_plus);
    EXPECT_NEAR(two->y_plus->max, one->y_plus->max, 1e-7 * one->y_plus->max);
  }
}

// The four-block grid as a CGNS file, its conditions and connectivity
// inside, needs no grid.boundaries and gives the Plot3D file's loads.
TEST(LoadedGridTest, CgnsFileGivesThePlot3dFilesLoads) {
  const std::string common = R"("flow": {"mach": 2.5, "alpha_deg": 3},
      "reference": {"length": 2, "moment_center": {"x": 6}},
      "numerics": {"cfl": 10, "steady_residual_drop": 12,
                   "steady_max_iterations": 60})";
  auto generated = spec::ResolveCase(Parse(absl::StrFormat(
                                         R"({"name": "generated",
              "geometry": {"ogive_cylinder": {"diameter": 2,
                  "nose_length_calibers": 3, "total_length_calibers": 5}},
              "grid": {"axial": 16, "circumferential": 12, "normal": 20,
                       "wall_spacing": 0.02, "growth_limit": 1.25}, %s})",
                                         common)),
                                     spec::ResolveOptions());
  ASSERT_TRUE(generated.ok()) << generated.status();
  const grid::StructuredGrid g =
      FourBlocks(generated->flow.geometry_units_grid);
  const auto xyz = testing::Scratch("four.xyz");
  const auto cgns = testing::Scratch("four.cgns");
  ASSERT_TRUE(
      grid::WritePlot3d(g.blocks, xyz.string(), grid::Plot3dFormat::kBinary)
          .ok());
  ASSERT_TRUE(grid::WriteCgnsGrid(g, nullptr, cgns.string()).ok());
  auto from_plot3d = spec::ResolveCase(
      Parse(absl::StrFormat(
          R"({"name": "p3d", "grid": {"plot3d_file": "%s", "boundaries": [%s]},
              %s})",
          xyz.string(), PatchesJson(g), common)),
      spec::ResolveOptions());
  auto from_cgns = spec::ResolveCase(
      Parse(absl::StrFormat(
          R"({"name": "cgns", "grid": {"cgns_file": "%s"}, %s})", cgns.string(),
          common)),
      spec::ResolveOptions());
  ASSERT_TRUE(from_plot3d.ok()) << from_plot3d.status();
  ASSERT_TRUE(from_cgns.ok()) << from_cgns.status();
  EXPECT_EQ(from_cgns->flow.grid.grid.blocks,
            from_plot3d->flow.grid.grid.blocks);
  EXPECT_EQ(from_cgns->flow.grid.grid.interfaces.size(),
            from_plot3d->flow.grid.grid.interfaces.size());
  auto ra = RunSteady(from_plot3d->flow);
  auto rb = RunSteady(from_cgns->flow);
  ASSERT_TRUE(ra.ok()) << ra.status();
  ASSERT_TRUE(rb.ok()) << rb.status();
  ASSERT_GT(std::abs(ra->coefficients.CN), 0.05);
  EXPECT_NEAR(rb->coefficients.CN, ra->coefficients.CN, 1e-12);
  EXPECT_NEAR(rb->coefficients.CA, ra->coefficients.CA, 1e-12);
  EXPECT_NEAR(rb->coefficients.Cm, ra->coefficients.Cm, 1e-12);

  // Both files at once, and a CGNS file that is not one.
  auto both =
      spec::ResolveCase(Parse(absl::StrFormat(
                            R"({"name": "both", "grid": {"cgns_file": "%s",
              "plot3d_file": "%s"}, %s})",
                            cgns.string(), xyz.string(), common)),
                        spec::ResolveOptions());
  ASSERT_FALSE(both.ok());
  EXPECT_THAT(
      both.status().message(),
      ::testing::HasSubstr("give one of grid.plot3d_file, grid.cgns_file"));
  auto not_cgns = spec::ResolveCase(
      Parse(absl::StrFormat(R"({"name": "x", "grid": {"cgns_file": "%s"}, %s})",
                            xyz.string(), common)),
      spec::ResolveOptions());
  ASSERT_FALSE(not_cgns.ok());
  EXPECT_THAT(not_cgns.status().message(),
              ::testing::AllOf(::testing::HasSubstr("grid.cgns_file"),
                               ::testing::HasSubstr("not a CGNS file")));
}

}  // namespace
}  // namespace dynderiv::run
