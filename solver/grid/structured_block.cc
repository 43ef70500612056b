#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

StructuredBlock::StructuredBlock(int ni, int nj, int nk)
    : ni_(ni), nj_(nj), nk_(nk) {
  assert(ni >= 2 && nj >= 2 && nk >= 2);
  const auto n = static_cast<size_t>(PointCount());
  x_.assign(n, 0.0);
  y_.assign(n, 0.0);
  z_.assign(n, 0.0);
}

const char* BlockFaceName(BlockFace face) {
  switch (face) {
    case BlockFace::kIMin:
      return "i_min";
    case BlockFace::kIMax:
      return "i_max";
    case BlockFace::kJMin:
      return "j_min";
    case BlockFace::kJMax:
      return "j_max";
    case BlockFace::kKMin:
      return "k_min";
    case BlockFace::kKMax:
      return "k_max";
  }
  return "?";
}

int64_t StructuredGrid::CellCount() const {
  int64_t n = 0;
  for (const StructuredBlock& block : blocks) n += block.CellCount();
  return n;
}

int64_t StructuredGrid::PointCount() const {
  int64_t n = 0;
  for (const StructuredBlock& block : blocks) n += block.PointCount();
  return n;
}

}  // namespace dynderiv::grid
