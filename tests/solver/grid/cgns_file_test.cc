// CGNS files: a multi-block grid written and read back is the same grid; a
// file written here with libcgns in another tool's conventions (zones in
// another order, family BCs, a left-handed zone, each connection once,
// ranges running backwards) loads as a sound grid; bad files are refused
// naming the zone and the problem.
#include "solver/grid/cgns_file.h"

#include <cgnslib.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "solver/grid/block_interface.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/block_split.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

std::string Scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "dynderiv_cgns";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

StructuredGrid SplitBox() {
  StructuredGrid g = flow::testing::PatchedBox(8, 6, 4);
  g = *SplitBlock(g, 0, 0, 3);
  g = *SplitBlock(g, 1, 2, 2);
  g = *ReindexBlock(g, 2, {2, -1, 3});
  return g;
}

bool Covered(const StructuredGrid& g) {
  for (const auto& face : FaceCoverage(g)) {
    for (int c : face) {
      if (c != 1) return false;
    }
  }
  return true;
}

TEST(CgnsFileTest, AWrittenGridReadsBackTheSame) {
  const StructuredGrid g = SplitBox();
  const std::string path = Scratch("round_trip.cgns");
  std::vector<std::vector<CellField>> fields;
  for (const StructuredBlock& b : g.blocks) {
    fields.push_back(
        {{"density", 1, ComputeMetrics(b).volume},
         {"velocity", 3, std::vector<double>(3 * size_t(b.CellCount()), 0.5)}});
  }
  ASSERT_TRUE(WriteCgnsGrid(g, &fields, path).ok());
  auto read = ReadCgnsGrid(path, 1'000'000);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->grid.blocks.size(), g.blocks.size());
  EXPECT_TRUE(read->notes.empty());
  for (size_t b = 0; b < g.blocks.size(); ++b) {
    EXPECT_EQ(read->grid.blocks[b], g.blocks[b]);  // to the last bit
    EXPECT_EQ(ComputeMetrics(read->grid.blocks[b]).volume,
              ComputeMetrics(g.blocks[b]).volume);
  }
  // The periodic seams travel as periodic connections and come back as
  // periodic patches.
  const StructuredGrid& expected = g;
  EXPECT_EQ(read->grid.patches.size(), expected.patches.size());
  for (const BoundaryPatch& p : expected.patches) {
    EXPECT_NE(
        std::find(read->grid.patches.begin(), read->grid.patches.end(), p),
        read->grid.patches.end());
  }
  ASSERT_EQ(read->grid.interfaces.size(), expected.interfaces.size());
  for (const BlockInterface& c : expected.interfaces) {
    const bool found = std::any_of(
        read->grid.interfaces.begin(), read->grid.interfaces.end(),
        [&](const BlockInterface& o) {
          const BlockInterface& same = o.block == c.block ? o : Reversed(o);
          return same.begin == c.begin && same.end == c.end &&
                 same.donor == c.donor && same.transform == c.transform &&
                 (same.translation - c.translation).norm() < 1e-12;
        });
    EXPECT_TRUE(found) << "interface of block " << c.block;
  }
  EXPECT_TRUE(Covered(read->grid));
}

// Another tool's file: zones named and ordered its way, walls and far
// field by family, the second zone left-handed (x runs backwards with i),
// one record per connection, in the donor zone, its range backwards.
void WriteForeignFile(const std::string& path, bool with_connection,
                      double shift, double poison) {
  // Two boxes side by side in x: [0, 1] and [1, 2], 3 x 3 x 3 nodes each.
  const int n = 3;
  int fn = 0, B = 0;
  ASSERT_EQ(cg_open(path.c_str(), CG_MODE_WRITE, &fn), CG_OK);
  ASSERT_EQ(cg_base_write(fn, "Mesh", 3, 3, &B), CG_OK);
  int F = 0, FB = 0;
  ASSERT_EQ(cg_family_write(fn, B, "BODY", &F), CG_OK);
  ASSERT_EQ(cg_fambc_write(fn, B, F, "FamBC", BCWallViscous, &FB), CG_OK);
  ASSERT_EQ(cg_family_write(fn, B, "OUTER", &F), CG_OK);
  ASSERT_EQ(cg_fambc_write(fn, B, F, "FamBC", BCFarfield, &FB), CG_OK);
  const char* names[2] = {"right_lefthanded", "left"};
  for (int zone = 0; zone < 2; ++zone) {
    const cgsize_t size[9] = {n, n, n, n - 1, n - 1, n - 1, 0, 0, 0};
    int Z = 0, C = 0;
    ASSERT_EQ(cg_zone_write(fn, B, names[zone], size, Structured, &Z), CG_OK);
    std::vector<double> x, y, z;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          // Zone 0 (the right box) runs x backwards: left-handed.
          x.push_back(zone == 0 ? 2.0 - 0.5 * i : 0.5 * i);
          y.push_back(0.5 * j);
          z.push_back(0.5 * k + 0.01 * i * j);
        }
      }
    }
    if (zone == 0 && poison != 0.0) y[5] = poison;
    ASSERT_EQ(cg_coord_write(fn, B, Z, RealDouble, "CoordinateX", x.data(), &C),
              CG_OK);
    ASSERT_EQ(cg_coord_write(fn, B, Z, RealDouble, "CoordinateY", y.data(), &C),
              CG_OK);
    ASSERT_EQ(cg_coord_write(fn, B, Z, RealDouble, "CoordinateZ", z.data(), &C),
              CG_OK);
    // Faces: zone 0's i = 1 face is x = 2 (outer), its i = n face is x = 1
    // (the connection); zone 1's i = 1 is x = 0, i = n is x = 1.
    const int outer_i = zone == 0 ? 1 : 1;
    struct Bc {
      const char* name;
      cgsize_t range[6];
      BCType_t type;
      const char* family;
    };
    const Bc bcs[] = {
        {"outer_i", {outer_i, 1, 1, outer_i, n, n}, FamilySpecified, "OUTER"},
        // Backwards: from the high corner to the low one.
        {"floor", {n, n, 1, 1, 1, 1}, FamilySpecified, "BODY"},
        {"top", {1, 1, n, n, n, n}, BCFarfield, nullptr},
        {"side_j1", {1, 1, 1, n, 1, n}, BCSymmetryPlane, nullptr},
        {"side_jn", {1, n, 1, n, n, n}, BCSymmetryPlane, nullptr},
    };
    for (const Bc& bc : bcs) {
      int BC = 0;
      ASSERT_EQ(cg_boco_write(fn, B, Z, bc.name, bc.type, PointRange, 2,
                              bc.range, &BC),
                CG_OK);
      if (bc.family != nullptr) {
        ASSERT_EQ(cg_goto(fn, B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"),
                  CG_OK);
        ASSERT_EQ(cg_famname_write(bc.family), CG_OK);
      }
    }
    if (zone == 1 && with_connection) {
      // Zone 1's i = n face against zone 0's i = n face: i runs opposite
      // ways, j and k the same; given once, from the high corner.
      const cgsize_t range[6] = {n, n, n, n, 1, 1};
      const cgsize_t donor[6] = {n, n, n, n, 1, 1};
      const int transform[3] = {-1, 2, 3};
      // Mismatched: the donor's other i face (x = 2), the same size.
      const cgsize_t wrong[6] = {1, n, n, 1, 1, 1};
      int I = 0;
      ASSERT_EQ(cg_1to1_write(fn, B, Z, "cut", names[0], range,
                              shift != 0.0 ? wrong : donor, transform, &I),
                CG_OK);
    }
  }
  ASSERT_EQ(cg_close(fn), CG_OK);
}

TEST(CgnsFileTest, AnotherToolsFileLoadsAsASoundGrid) {
  const std::string path = Scratch("foreign.cgns");
  WriteForeignFile(path, true, 0.0, 0.0);
  auto read = ReadCgnsGrid(path, 1'000'000);
  ASSERT_TRUE(read.ok()) << read.status();
  // libcgns lists a base's zones by name.
  EXPECT_EQ(read->zones,
            (std::vector<std::string>{"left", "right_lefthanded"}));
  ASSERT_EQ(read->notes.size(), 1u);
  EXPECT_THAT(read->notes[0], HasSubstr("'right_lefthanded' was left-handed"));
  for (const StructuredBlock& b : read->grid.blocks) {
    const auto v = ComputeMetrics(b).volume;
    EXPECT_GT(*std::min_element(v.begin(), v.end()), 0.0);
  }
  ASSERT_EQ(read->grid.interfaces.size(), 1u);
  BlockInterface c = read->grid.interfaces[0];
  EXPECT_TRUE(CheckInterface(read->grid, "cut", c).ok());
  EXPECT_TRUE(Covered(read->grid));
  int walls = 0, far = 0;
  for (const BoundaryPatch& p : read->grid.patches) {
    walls += p.kind == BoundaryKind::kWall;
    far += p.kind == BoundaryKind::kFarField;
  }
  EXPECT_EQ(walls, 2);  // by family, BCWallViscous
  EXPECT_EQ(far, 4);    // by family and by type
}

TEST(CgnsFileTest, BadFilesAreRefusedNamingTheZone) {
  {
    const std::string path = Scratch("empty.cgns");
    int fn = 0, B = 0;
    ASSERT_EQ(cg_open(path.c_str(), CG_MODE_WRITE, &fn), CG_OK);
    ASSERT_EQ(cg_base_write(fn, "Base", 3, 3, &B), CG_OK);
    ASSERT_EQ(cg_close(fn), CG_OK);
    EXPECT_THAT(ReadCgnsGrid(path, 1'000'000).status().message(),
                HasSubstr("the base has no zones"));
  }
  {
    const std::string path = Scratch("unstructured.cgns");
    int fn = 0, B = 0, Z = 0;
    ASSERT_EQ(cg_open(path.c_str(), CG_MODE_WRITE, &fn), CG_OK);
    ASSERT_EQ(cg_base_write(fn, "Base", 3, 3, &B), CG_OK);
    const cgsize_t size[3] = {4, 1, 0};
    ASSERT_EQ(cg_zone_write(fn, B, "tets", size, Unstructured, &Z), CG_OK);
    ASSERT_EQ(cg_close(fn), CG_OK);
    EXPECT_THAT(ReadCgnsGrid(path, 1'000'000).status().message(),
                HasSubstr("zone 'tets' is Unstructured"));
  }
  {
    // No connection: the two faces at x = 1 have no condition.
    const std::string path = Scratch("unconnected.cgns");
    WriteForeignFile(path, false, 0.0, 0.0);
    auto read = ReadCgnsGrid(path, 1'000'000);
    ASSERT_TRUE(read.ok()) << read.status();
    EXPECT_FALSE(Covered(read->grid));
  }
  {
    const std::string path = Scratch("mismatched.cgns");
    WriteForeignFile(path, true, 1.0, 0.0);
    EXPECT_THAT(ReadCgnsGrid(path, 1'000'000).status().message(),
                HasSubstr("zone 'left' connection 'cut' (block 0 face i_max "
                          "to block 1 face i_min): node"));
  }
  {
    const std::string path = Scratch("nan.cgns");
    WriteForeignFile(path, true, 0.0, std::numeric_limits<double>::quiet_NaN());
    EXPECT_THAT(ReadCgnsGrid(path, 1'000'000).status().message(),
                HasSubstr("zone 'right_lefthanded': CoordinateY is nan at "
                          "node (3, 2, 1)"));
  }
  EXPECT_EQ(ReadCgnsGrid(Scratch("missing.cgns"), 1000).status().code(),
            absl::StatusCode::kNotFound);
  {
    const std::string path = Scratch("big.cgns");
    WriteForeignFile(path, true, 0.0, 0.0);
    EXPECT_EQ(ReadCgnsGrid(path, 10).status().code(),
              absl::StatusCode::kResourceExhausted);
  }
}

}  // namespace
}  // namespace dynderiv::grid
