// A Plot3D grid file (grid.plot3d_file; ASCII or binary, told apart by the
// reader) through ReadPlot3d. Invariant: a grid that reads is written as
// binary and read back identical, and as ASCII read back with the same
// block dimensions.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/grid/plot3d.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dynderiv;
  constexpr int64_t kMaxPoints = 100000;
  const std::string path = fuzz::WriteInputFile("plot3d_fuzz", data, size);
  absl::StatusOr<std::vector<grid::StructuredBlock>> blocks =
      grid::ReadPlot3d(path, kMaxPoints);
  if (!blocks.ok()) {
    FUZZ_CHECK(absl::IsInvalidArgument(blocks.status()),
               std::string(blocks.status().message()).c_str());
    return 0;
  }
  const std::string binary = path + ".xyz";
  FUZZ_CHECK(
      grid::WritePlot3d(*blocks, binary, grid::Plot3dFormat::kBinary).ok(),
      "a grid that was read does not write");
  auto back = grid::ReadPlot3d(binary, kMaxPoints);
  FUZZ_CHECK(back.ok() && *back == *blocks, "binary round trip");
  const std::string ascii = path + ".txt";
  FUZZ_CHECK(grid::WritePlot3d(*blocks, ascii, grid::Plot3dFormat::kAscii).ok(),
             "a grid that was read does not write as ASCII");
  auto text = grid::ReadPlot3d(ascii, kMaxPoints);
  FUZZ_CHECK(text.ok() && text->size() == blocks->size(), "ASCII round trip");
  for (size_t b = 0; b < blocks->size(); ++b) {
    FUZZ_CHECK((*text)[b].ni() == (*blocks)[b].ni() &&
                   (*text)[b].nj() == (*blocks)[b].nj() &&
                   (*text)[b].nk() == (*blocks)[b].nk(),
               "ASCII round trip dimensions");
  }
  std::filesystem::remove(binary);
  std::filesystem::remove(ascii);
  return 0;
}
