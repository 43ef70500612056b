// End to end: `dynderiv grid` on case files, as a user runs it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "tests/support/cli_run.h"

namespace dynderiv {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using ::testing::HasSubstr;
using testing::Scratch;

CliRun RunCli(const std::string& args) {
  return testing::RunCli(DYNDERIV_CLI, args);
}

std::string WriteCase(const std::string& name, const nlohmann::json& spec) {
  const fs::path path = Scratch(name);
  std::ofstream(path) << spec.dump(2);
  return path.string();
}

nlohmann::json BluntCone() {
  return nlohmann::json::parse(R"({
    "name": "blunt cone",
    "geometry": {"blunt_cone": {"half_angle_deg": 10, "nose_radius": 0.15,
                                "base_radius": 0.5}},
    "grid": {"axial": 24, "circumferential": 12, "normal": 24,
             "half_body": true, "wall_spacing": 0.01},
    "flow": {"mach": 3.0}
  })");
}

// A flat plate: its k_min face carries two patches over index ranges.
nlohmann::json Plate() {
  return nlohmann::json::parse(R"({
    "name": "plate",
    "geometry": {"flat_plate": {"length": 1}},
    "grid": {"axial": 40, "normal": 36, "wall_spacing": 0.001},
    "flow": {"mach": 0.3, "model": "LAMINAR", "reynolds": 1e5}
  })");
}

TEST(GridCliTest, EveryExampleCaseMakesAGrid) {
  for (const auto& entry :
       fs::directory_iterator(fs::path(DYNDERIV_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".json") continue;
    const fs::path out = Scratch(entry.path().stem().string());
    const CliRun r = RunCli("grid " + entry.path().string() + " --out " +
                            out.string() + " --quality --json");
    ASSERT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    const auto& block = doc["blocks"][0];
    EXPECT_EQ(doc["cells"].get<int64_t>(),
              (block["ni"].get<int64_t>() - 1) *
                  (block["nj"].get<int64_t>() - 1) *
                  (block["nk"].get<int64_t>() - 1));
    EXPECT_EQ(doc["quality"]["non_positive_volumes"], 0);
    EXPECT_LT(doc["quality"]["max_closure_error"].get<double>(), 1e-14);
    EXPECT_EQ(doc["boundaries"].size(), 6u);
    EXPECT_TRUE(fs::exists(out / "grid.xyz"));
    EXPECT_TRUE(fs::exists(out / "boundaries.json"));
  }
}

// Generated → written → loaded back through grid.plot3d_file with the
// written boundaries: the same cells and exactly the same metrics.
TEST(GridCliTest, Plot3dFileRoundTripGivesIdenticalQuality) {
  for (const auto& [name, spec] :
       {std::pair{"cone", BluntCone()}, std::pair{"plate", Plate()}}) {
    for (const std::string format : {"plot3d-binary", "plot3d-ascii"}) {
      const fs::path out = Scratch(name + format);
      const CliRun made =
          RunCli("grid " + WriteCase("made.json", spec) + " --out " +
                 out.string() + " --format " + format + " --quality --json");
      ASSERT_EQ(made.exit_code, 0) << made.err;
      nlohmann::json loaded_case = {
          {"name", "loaded"},
          {"grid", {{"plot3d_file", (out / "grid.xyz").string()}}},
          {"reference", {{"length", 1.0}}}};
      std::ifstream boundaries(out / "boundaries.json");
      loaded_case["grid"]["boundaries"] =
          nlohmann::json::parse(boundaries)["boundaries"];
      const CliRun loaded = RunCli(
          "grid " + WriteCase("loaded.json", loaded_case) + " --out " +
          Scratch(name + format + "_again").string() + " --quality --json");
      ASSERT_EQ(loaded.exit_code, 0) << loaded.err;
      const auto a = nlohmann::json::parse(made.out);
      const auto b = nlohmann::json::parse(loaded.out);
      EXPECT_EQ(a["quality"], b["quality"]) << name << " " << format;
      EXPECT_EQ(a["blocks"], b["blocks"]);
      EXPECT_EQ(a["boundaries"], b["boundaries"]);
      EXPECT_THAT(b["description"].get<std::string>(),
                  HasSubstr("Plot3D file"));
    }
  }
}

// The plate's two k_min patches, written with their ranges; a gap or an
// overlap between patches of a face is named.
TEST(GridCliTest, PatchesOverIndexRangesAreWrittenAndChecked) {
  const fs::path out = Scratch("plate");
  const CliRun made = RunCli("grid " + WriteCase("plate.json", Plate()) +
                             " --out " + out.string() + " --json");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  std::ifstream in(out / "boundaries.json");
  const nlohmann::json patches = nlohmann::json::parse(in)["boundaries"];
  ASSERT_EQ(patches.size(), 7u);
  int ranged = 0;
  for (const auto& p : patches) ranged += p.contains("range") ? 1 : 0;
  EXPECT_EQ(ranged, 2);
  const CliRun text = RunCli("grid " + WriteCase("plate.json", Plate()) +
                             " --out " + Scratch("plate_text").string());
  EXPECT_THAT(text.out, HasSubstr("block 0 k_min  wall  cells ["));

  auto loaded = [&](const nlohmann::json& boundaries) {
    nlohmann::json spec = {{"name", "loaded"},
                           {"grid",
                            {{"plot3d_file", (out / "grid.xyz").string()},
                             {"boundaries", boundaries}}},
                           {"reference", {{"length", 1.0}}}};
    return RunCli("grid " + WriteCase("loaded.json", spec) + " --out " +
                  Scratch("plate_again").string());
  };
  // The symmetry patch ahead of the leading edge is index 4, the wall 5.
  ASSERT_EQ(patches[4]["kind"], "symmetry");
  nlohmann::json gap = patches;
  gap[4]["range"]["end1"] = gap[4]["range"]["end1"].get<int>() - 1;
  CliRun r = loaded(gap);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("block 0 face K_MIN: its patches leave cell"));
  nlohmann::json overlap = patches;
  overlap[5].erase("range");
  r = loaded(overlap);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("grid.boundaries[5] = block 0 face K_MIN: "
                               "overlaps another condition"));
  nlohmann::json outside = patches;
  outside[5]["range"]["end1"] = 1000;
  r = loaded(outside);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("grid.boundaries[5].range"));
  // Past INT_MAX: refused, not wrapped to a negative index.
  nlohmann::json wrapped = patches;
  wrapped[4]["range"]["begin1"] = 3000000000u;
  r = loaded(wrapped);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("grid.boundaries[4].range = [3000000000"));
}

TEST(GridCliTest, TextReportAndVtkOutput) {
  const fs::path out = Scratch("vtk");
  const CliRun r = RunCli("grid " + WriteCase("cone.json", BluntCone()) +
                          " --out " + out.string() + " --format vtk --quality");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("blunt_cone body of revolution, half body"));
  EXPECT_THAT(r.out, HasSubstr("block 0 i_min  axis"));
  EXPECT_THAT(r.out, HasSubstr("min orthogonality"));
  EXPECT_THAT(r.out, HasSubstr("non-positive volumes   0"));
  EXPECT_TRUE(fs::exists(out / "grid.vts"));
}

TEST(GridCliTest, BadSpecsNameTheField) {
  struct Expectation {
    const char* pointer;  // JSON pointer into the blunt-cone case
    nlohmann::json value;
    const char* message;
  };
  const std::vector<Expectation> cases = {
      {"/geometry/blunt_cone/half_angle_deg", 75,
       "geometry.blunt_cone.half_angle_deg = 75: must be in (0, 60)"},
      {"/geometry/blunt_cone/half_angle_deg", 0, "half_angle_deg = 0"},
      {"/geometry/blunt_cone/nose_radius", 0.5,
       "geometry.blunt_cone.nose_radius = 0.5: must be smaller than "
       "base_radius = 0.5"},
      {"/geometry/blunt_cone/base_radius", -1,
       "geometry.blunt_cone.base_radius = -1: must be"},
      {"/geometry", nlohmann::json::parse(R"({"ogive_cylinder":
          {"diameter": 1, "nose_length_calibers": 4,
           "total_length_calibers": 3}})"),
       "nose cannot be longer than the body"},
      {"/geometry", nlohmann::json::parse(R"({"sharp_cone":
          {"half_angle_deg": 10, "length": -2}})"),
       "geometry.sharp_cone.length = -2"},
      {"/grid/axial", 4, "grid.axial = 4: must be in [8, 100000]"},
      {"/grid/normal", 6, "grid.normal = 6: must be in [8, "},
      {"/grid/circumferential", 2, "grid.circumferential = 2: must be in [4, "},
      {"/grid/growth_limit", 2.0, "grid.growth_limit = 2: must be in (1, 1.5]"},
      {"/grid/wall_spacing", -0.001, "grid.wall_spacing = -0.001"},
      {"/grid/outer_distance", 0.1,
       "grid.outer_distance = 0.1 reference "
       "lengths puts the outer boundary inside"},
      {"/flow/mach", 0.8, "a subsonic freestream needs a wake grid"},
      {"/flow/mach", 0, "flow.mach = (absent): is required, in (0, 20]"},
      // The same freestream check as `dynderiv run`: an explicit 0 is not
      // the default.
      {"/flow/gamma", 0, "flow.gamma = 0: must be in (1, 2]"},
      {"/grid/plot3d_file", "/nonexistent/grid.xyz",
       "grid.plot3d_file: /nonexistent/grid.xyz: cannot open"},
      {"/grid/axail", 10, "axail"},
  };
  for (const auto& c : cases) {
    nlohmann::json spec = BluntCone();
    spec[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const CliRun r = RunCli("grid " + WriteCase("bad.json", spec) + " --out " +
                            Scratch("bad").string());
    EXPECT_EQ(r.exit_code, 2) << c.pointer;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.pointer;
    EXPECT_TRUE(r.out.empty()) << c.pointer;
  }
  const std::string good = WriteCase("good.json", BluntCone());
  const CliRun big = RunCli("grid " + good + " --out " +
                            Scratch("big").string() + " --max-cells 1000");
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_THAT(big.err,
              HasSubstr("axial x circumferential x normal = 24 x 12 x 24 = "
                        "6912 cells exceeds the configured maximum of 1000"));
  const CliRun format = RunCli("grid " + good + " --out " +
                               Scratch("f").string() + " --format tecplot");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_THAT(format.err, HasSubstr("--format 'tecplot' is not known"));
  // CGNS is known: the grid with its conditions inside.
  const CliRun cgns = RunCli("grid " + good + " --out " +
                             Scratch("c").string() + " --format cgns");
  EXPECT_EQ(cgns.exit_code, 0) << cgns.err;
  EXPECT_TRUE(std::filesystem::exists(Scratch("c") / "grid.cgns"));
  const CliRun missing =
      RunCli("grid /nonexistent.json --out " + Scratch("m").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.json: cannot open"));
}

TEST(GridCliTest, BadPlot3dFilesAndBoundariesAreNamed) {
  const fs::path out = Scratch("made");
  ASSERT_EQ(RunCli("grid " + WriteCase("cone.json", BluntCone()) + " --out " +
                   out.string())
                .exit_code,
            0);
  std::ofstream(Scratch("garbage.xyz")) << "2\n3 3 3\n1 2 3 4\n";
  auto loaded = [&](const std::string& file, const nlohmann::json& patches) {
    nlohmann::json spec = {
        {"name", "loaded"},
        {"grid", {{"plot3d_file", file}, {"boundaries", patches}}},
        {"reference", {{"length", 1.0}}}};
    return RunCli("grid " + WriteCase("loaded.json", spec) + " --out " +
                  Scratch("again").string());
  };
  std::ifstream in(out / "boundaries.json");
  const nlohmann::json patches = nlohmann::json::parse(in)["boundaries"];

  CliRun r = loaded(Scratch("garbage.xyz").string(), patches);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("grid.plot3d_file"));
  EXPECT_THAT(r.err, HasSubstr("block 1 has dimensions 1 x 2 x 3"));

  nlohmann::json missing_face = patches;
  missing_face.erase(3);
  r = loaded((out / "grid.xyz").string(), missing_face);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(
      r.err, HasSubstr("grid.boundaries = block 0 face J_MAX: every block face "
                       "needs a boundary condition"));

  nlohmann::json bad_kind = patches;
  bad_kind[1]["kind"] = "outflow";
  r = loaded((out / "grid.xyz").string(), bad_kind);
  EXPECT_THAT(r.err, HasSubstr("grid.boundaries[1].kind = \"outflow\""));

  nlohmann::json bad_block = patches;
  bad_block[0]["block"] = 4;
  r = loaded((out / "grid.xyz").string(), bad_block);
  EXPECT_THAT(r.err, HasSubstr("grid.boundaries[0].block = 4"));

  r = loaded((out / "grid.xyz").string(), nlohmann::json::array());
  EXPECT_THAT(r.err, HasSubstr("needs a boundary condition for every"));
}

}  // namespace
}  // namespace dynderiv
