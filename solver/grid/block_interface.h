#ifndef DYNDERIV_SOLVER_GRID_BLOCK_INTERFACE_H_
#define DYNDERIV_SOLVER_GRID_BLOCK_INTERFACE_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// A box of nodes, both corners inclusive, lo <= hi in every direction; a
// face patch is flat in its normal direction.
struct NodeBox {
  NodeIndex lo{0, 0, 0}, hi{0, 0, 0};

  friend bool operator==(const NodeBox&, const NodeBox&) = default;
};

// Whether |t| is a permutation of 1, 2, 3 (CGNS's transform notation).
bool IsSignedPermutation(const std::array<int, 3>& t);

// The donor node of block node `node` (BlockInterface's linear map).
NodeIndex DonorNode(const BlockInterface& c, const NodeIndex& node);

// The same connection seen from its donor.
BlockInterface Reversed(const BlockInterface& c);

// The face of `block` a flat node box lies on: the direction in which it
// is flat, at index 0 or n − 1. INVALID_ARGUMENT when it is not flat in
// exactly one such direction or reaches past the block.
absl::StatusOr<BlockFace> FaceOfBox(const StructuredBlock& block,
                                    const NodeBox& box);

// The nodes a patch covers, and back: the patch of `kind` over a flat box
// on a face of `block`.
NodeBox PatchBox(const StructuredBlock& block, const BoundaryPatch& patch);
BoundaryPatch PatchOfBox(int block_index, const StructuredBlock& block,
                         BlockFace face, const NodeBox& box, BoundaryKind kind);

// The patch (kind kInterface) of the interface's `block` side.
// REQUIRES: CheckInterface passed.
BoundaryPatch InterfacePatch(const StructuredGrid& grid,
                             const BlockInterface& c);

// What the solver needs of an interface, checked: blocks and ranges within
// the grid and on a face each, the transform a signed permutation that maps
// the range onto the donor range and the block's face onto the donor's
// face, and the nodes coincident within `tolerance` times the shortest
// nonzero edge of the face. Sets the transform's normal entry from the two
// faces (tools disagree on its sign; the faces decide it). INVALID_ARGUMENT
// naming `what` ("interface 3"), both faces and the problem.
absl::Status CheckInterface(const StructuredGrid& grid, const std::string& what,
                            BlockInterface& c, double tolerance = 1e-6);

// The 1-to-1 interfaces of the block faces that coincide node for node
// over a rectangle of at least one cell each way — whole faces, a face and
// part of another, or parts of two (faces split at different places), a
// face of the same block too (an O-grid's cut) — each once. Nodes coincide
// within `tolerance` times the face's shortest nonzero edge. Faces that
// collapse to a line or a point (an axis) are never matched. Each pair of
// faces gives one interface at most, and a face never matches a part of
// itself (a C-grid's wake cut): what is not found stays uncovered, for the
// case's boundaries to cover or refuse.
std::vector<BlockInterface> MatchBlockFaces(const StructuredGrid& grid,
                                            double tolerance = 1e-6);

// The boundary patches of block `b`, then one kInterface patch per side of
// an interface on it, in interface order (a block's own seam twice): what
// the solver's FlowBlock of that block holds.
std::vector<BoundaryPatch> BlockPatches(const StructuredGrid& grid, int b);

// Per block face (block·6 + face), per cell in BoundaryPatch order ((t1,
// t2), t1 fastest), how many patches and interface sides cover it.
std::vector<std::vector<int>> FaceCoverage(const StructuredGrid& grid);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_BLOCK_INTERFACE_H_
