#include "tests/solver/flow/flow_test_grids.h"

#include <cmath>

namespace dynderiv::flow::testing {

grid::StructuredBlock DistortedBox(int ci, int cj, int ck) {
  grid::StructuredBlock b(ci + 1, cj + 1, ck + 1);
  for (int k = 0; k <= ck; ++k) {
    for (int j = 0; j <= cj; ++j) {
      for (int i = 0; i <= ci; ++i) {
        const double x = 1.2 * i / ci, y = 1.0 * j / cj, z = 0.8 * k / ck;
        const double s = std::sin(M_PI * x) * std::sin(M_PI * y) *
                         std::sin(1.25 * M_PI * z);
        b.SetPoint(i, j, k,
                   {x + 0.03 * s, y + 0.04 * s * std::cos(z), z + 0.02 * s});
      }
    }
  }
  return b;
}

std::vector<grid::BoundaryPatch> OpenBoxPatches() {
  using grid::BlockFace;
  return {{0, BlockFace::kIMin, "supersonic_inflow"},
          {0, BlockFace::kIMax, "supersonic_outflow"},
          {0, BlockFace::kJMin, "periodic"},
          {0, BlockFace::kJMax, "periodic"},
          {0, BlockFace::kKMin, "far_field"},
          {0, BlockFace::kKMax, "far_field"}};
}

}  // namespace dynderiv::flow::testing
