#ifndef DYNDERIV_SOLVER_GRID_BLOCK_SPLIT_H_
#define DYNDERIV_SOLVER_GRID_BLOCK_SPLIT_H_

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// Block `b` cut at node `at` of direction `d` (0 = i, 1 = j, 2 = k): block
// b keeps nodes 0 to `at`, a new last block gets `at` to n − 1, and a new
// interface joins them. Patches and interfaces follow their cells (split
// where they straddle the cut); a periodic pair of patches in direction d
// becomes an interface between the two ends. INVALID_ARGUMENT for a block,
// direction or node out of range (0 < at < n − 1).
absl::StatusOr<StructuredGrid> SplitBlock(const StructuredGrid& grid, int b,
                                          int d, int at);

// Block `b` with its index directions permuted and reversed: old direction
// d becomes new direction |t[d]| − 1, reversed where t[d] < 0 (CGNS's
// transform notation). Patches and interfaces are carried over. A
// transform of determinant −1 makes a right-handed block left-handed and
// back. INVALID_ARGUMENT when `t` is not a signed permutation.
absl::StatusOr<StructuredGrid> ReindexBlock(const StructuredGrid& grid, int b,
                                            const std::array<int, 3>& t);

// Every pair of periodic patches of a block (the two faces of one
// direction) as the interface between them: how a file format without a
// periodic boundary kind (CGNS) holds a seam.
StructuredGrid PeriodicPatchesAsInterfaces(StructuredGrid grid);

// The reverse: a block's own interface between the whole of its two
// faces of one direction, index for index (transform 1, 2, 3), as a pair
// of periodic patches, which the implicit operator couples where it lags an
// interface.
StructuredGrid SeamInterfacesAsPeriodicPatches(StructuredGrid grid);

// The 24 transforms of determinant +1 (the index orientations of a
// right-handed block).
std::vector<std::array<int, 3>> RightHandedTransforms();

// +1 or −1: the determinant of the transform's signed permutation.
int TransformDeterminant(const std::array<int, 3>& t);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_BLOCK_SPLIT_H_
