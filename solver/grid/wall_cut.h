#ifndef DYNDERIV_SOLVER_GRID_WALL_CUT_H_
#define DYNDERIV_SOLVER_GRID_WALL_CUT_H_

#include <vector>

#include "absl/status/statusor.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// A zero-thickness wall (a fin, a plate) on a block cut: the cells of the
// flat node box `wall` of the block side of interface `interface` become a
// wall patch on both sides of the cut, and the rest of the interface stays
// connected as up to four rectangular interfaces around it (ahead of and
// behind the wall in the face's first tangential direction, then beside it
// in the second). The interface's transform and translation carry over,
// so the donor side's wall is the image of `wall`. The new interfaces come
// last, the two wall patches after the existing patches (block side, then
// donor side).
//
// INVALID_ARGUMENT, naming the interface, when it does not exist or
// `wall` is not a rectangle of at least one cell each way inside its
// block side.
absl::StatusOr<StructuredGrid> CutWallIntoInterface(
    const StructuredGrid& grid, int interface, const NodeBox& wall,
    BoundaryKind kind = BoundaryKind::kWall);

// The same for a boundary patch (a fin on a half body's symmetry plane):
// the cells of `wall` take `kind`, and the rest of patch `patch` keeps its
// own kind as up to four patches around it.
absl::StatusOr<StructuredGrid> CutWallIntoPatch(
    const StructuredGrid& grid, int patch, const NodeBox& wall,
    BoundaryKind kind = BoundaryKind::kWall);

// The flat box `whole` less the flat box `hole` inside it (on the same
// face, flat in direction `normal`), as up to four boxes of at least one
// cell each way: [lo, hole.lo] and [hole.hi, hi] of the first tangential
// direction ((normal + 1) % 3) over the whole second, then the two sides of
// the hole in the second over the hole's first.
// REQUIRES: hole within whole, both flat in `normal`.
std::vector<NodeBox> BoxesAroundHole(const NodeBox& whole, const NodeBox& hole,
                                     int normal);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_WALL_CUT_H_
