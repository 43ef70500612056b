// A grid that comes from a Plot3D file (the user's mesh generator) runs the
// flow solver exactly as the generated one: the same grid written and read
// back, half and full body, in geometry units other than Lref, gives the
// same steady loads (and a loaded half body is known as one, so its loads
// are doubled too).
#include <gtest/gtest.h>

#include <filesystem>

#include "absl/strings/str_format.h"
#include "solver/grid/plot3d.h"
#include "solver/run/steady_run.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"
#include "tests/support/cli_run.h"

namespace dynderiv::run {
namespace {

const char* FaceKey(grid::BlockFace f) {
  static const char* keys[] = {"I_MIN", "I_MAX", "J_MIN",
                               "J_MAX", "K_MIN", "K_MAX"};
  return keys[static_cast<int>(f)];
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
  std::string patches;
  for (const grid::BoundaryPatch& p : a->flow.grid.grid.patches) {
    patches += absl::StrFormat(R"(%s{"block": 0, "face": "%s", "kind": "%s"})",
                               patches.empty() ? "" : ", ", FaceKey(p.face),
                               grid::BoundaryKindName(p.kind));
  }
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

TEST(LoadedGridTest, HalfBodyFromPlot3dGivesTheGeneratedLoads) {
  ExpectSameLoads(true);
}

TEST(LoadedGridTest, FullBodyFromPlot3dGivesTheGeneratedLoads) {
  ExpectSameLoads(false);
}

}  // namespace
}  // namespace dynderiv::run
