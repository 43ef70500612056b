#ifndef DYNDERIV_SOLVER_GRID_WALL_CELL_HEIGHT_H_
#define DYNDERIV_SOLVER_GRID_WALL_CELL_HEIGHT_H_

#include <array>

#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// The height of the cells on the wall patches, V / |S_wall| for each cell
// against a wall face: on a generated grid this is the first wall-normal
// spacing (grid.wall_spacing), so a loaded grid's y⁺ can be estimated the
// same way before it runs. Faces of zero area (a wall collapsing onto an
// axis) are skipped.
struct WallCellHeight {
  int wall_faces = 0;  // 0: the grid has no wall, and the rest is unset
  double max = 0.0;
  int block = 0;  // where the largest one is
  std::array<int, 3> cell{0, 0, 0};
};

WallCellHeight LargestWallCellHeight(const StructuredGrid& grid);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_WALL_CELL_HEIGHT_H_
