// Plot3D: bit-exact round trips in both formats, identical metrics from a
// grid read back, and a clear error for every kind of bad file.
#include "solver/grid/plot3d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "solver/geometry/analytic_bodies.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/body_of_revolution_grid.h"
#include "solver/grid/section_grid.h"

namespace dynderiv::grid {
namespace {

using ::testing::HasSubstr;

std::vector<StructuredBlock> TwoBlocks() {
  auto body = geometry::MakeBluntCone(
      {.half_angle_deg = 10.0, .nose_radius = 0.15, .base_radius = 0.5});
  BodyGridOptions o;
  o.axial = 12;
  o.circumferential = 6;
  o.normal = 22;
  o.wall_spacing = 0.01;
  o.growth_limit = 1.15;
  o.mach = 3.0;
  o.gamma = 1.4;
  auto a = GenerateBodyOfRevolutionGrid(**body, o);
  auto section = geometry::MakeSection(
      {.shape = geometry::SectionParams::Shape::kNaca4Digit,
       .naca_digits = "2412",
       .chord = 1.0});
  SectionGridOptions so;
  so.around = 16;
  so.normal = 26;
  so.far_field_radius = 4.0;
  so.wall_spacing = 0.02;
  so.growth_limit = 1.15;
  auto b = GenerateSectionGrid(**section, so);
  EXPECT_TRUE(a.ok() && b.ok());
  return {a->blocks[0], b->blocks[0]};
}

class Plot3dTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto dir = std::filesystem::temp_directory_path() /
                     (std::string("dynderiv_plot3d_") + info->name());
    std::filesystem::create_directories(dir);
    return (dir / name).string();
  }
  void WriteBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  std::string ReadBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string ErrorOf(const std::string& bytes, int64_t max_points = 1 << 24) {
    const std::string path = Path("bad.xyz");
    WriteBytes(path, bytes);
    auto blocks = ReadPlot3d(path, max_points);
    EXPECT_FALSE(blocks.ok());
    return std::string(blocks.status().message());
  }
};

TEST_F(Plot3dTest, RoundTripIsBitExactInBothFormats) {
  const std::vector<StructuredBlock> blocks = TwoBlocks();
  for (auto format : {Plot3dFormat::kAscii, Plot3dFormat::kBinary}) {
    const std::string path = Path("grid.xyz");
    ASSERT_TRUE(WritePlot3d(blocks, path, format).ok());
    auto back = ReadPlot3d(path, 1 << 24);
    ASSERT_TRUE(back.ok()) << back.status();
    ASSERT_EQ(back->size(), 2u);
    for (size_t b = 0; b < 2; ++b) {
      ASSERT_EQ((*back)[b].ni(), blocks[b].ni());
      EXPECT_EQ(std::memcmp((*back)[b].x().data(), blocks[b].x().data(),
                            blocks[b].x().size() * sizeof(double)),
                0);
      EXPECT_TRUE((*back)[b] == blocks[b]);
      const BlockMetrics m0 = ComputeMetrics(blocks[b]);
      const BlockMetrics m1 = ComputeMetrics((*back)[b]);
      EXPECT_EQ(m0.volume, m1.volume);
      EXPECT_EQ(m0.i_face_area, m1.i_face_area);
      EXPECT_EQ(m0.k_face_centre, m1.k_face_centre);
    }
  }
}

TEST_F(Plot3dTest, BinaryLayoutIsFortranUnformatted) {
  const std::vector<StructuredBlock> blocks = TwoBlocks();
  const std::string path = Path("grid.xyz");
  ASSERT_TRUE(WritePlot3d(blocks, path, Plot3dFormat::kBinary).ok());
  const std::string bytes = ReadBytes(path);
  int32_t words[5];
  std::memcpy(words, bytes.data(), sizeof words);
  EXPECT_EQ(words[0], 4);
  EXPECT_EQ(words[1], 2);
  EXPECT_EQ(words[2], 4);
  EXPECT_EQ(words[3], 24);
  EXPECT_EQ(words[4], blocks[0].ni());
  size_t expected = 12 + 32;
  for (const auto& b : blocks) expected += 8 + 24 * b.PointCount();
  EXPECT_EQ(bytes.size(), expected);
}

TEST_F(Plot3dTest, BadFilesGetClearErrors) {
  const std::vector<StructuredBlock> blocks = TwoBlocks();
  const std::string good = Path("good.xyz");
  ASSERT_TRUE(WritePlot3d(blocks, good, Plot3dFormat::kBinary).ok());
  const std::string binary = ReadBytes(good);
  ASSERT_TRUE(WritePlot3d(blocks, good, Plot3dFormat::kAscii).ok());
  const std::string ascii = ReadBytes(good);

  EXPECT_THAT(ErrorOf(binary.substr(0, binary.size() - 100)),
              HasSubstr("ends inside block 1"));
  EXPECT_THAT(ErrorOf(binary + "xx"), HasSubstr("unexpected data"));
  EXPECT_THAT(ErrorOf(ascii.substr(0, ascii.size() / 2)),
              HasSubstr("truncated"));
  EXPECT_THAT(ErrorOf(ascii + " 1.0"), HasSubstr("unexpected data"));
  EXPECT_THAT(ErrorOf("1\n4 4 1\n"), HasSubstr("must be >= 2"));
  EXPECT_THAT(ErrorOf("0\n"), HasSubstr("block count 0"));
  EXPECT_THAT(ErrorOf("1\n2 2 x\n"), HasSubstr("expected an integer"));
  EXPECT_THAT(ErrorOf("1\n2 2 2\n0 1 0 1 0 1 0 1 0 0 1 1 0 0 1 1 0 0 0 0 1 1 "
                      "1 nan\n"),
              HasSubstr("not finite"));
  EXPECT_THAT(ErrorOf(ascii, 100), HasSubstr("configured maximum of 100"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("empty"));

  // Binary: a corrupted dimensions marker, single precision, iblanking.
  std::string bad = binary;
  bad[12] = 7;
  EXPECT_THAT(ErrorOf(bad), HasSubstr("dimensions record"));
  auto with_block_marker = [&](uint32_t marker) {
    std::string b = binary;
    std::memcpy(&b[12 + 32], &marker, 4);
    return b;
  };
  const uint32_t n = uint32_t(blocks[0].PointCount());
  EXPECT_THAT(ErrorOf(with_block_marker(12 * n)),
              HasSubstr("single precision"));
  EXPECT_THAT(ErrorOf(with_block_marker(28 * n)), HasSubstr("iblank"));
  EXPECT_THAT(ErrorOf(with_block_marker(24 * n - 8)), HasSubstr("need"));

  auto missing = ReadPlot3d(Path("missing.xyz"), 100);
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace dynderiv::grid
