#include "solver/grid/wall_cut.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_format.h"

namespace dynderiv::grid {
namespace {

std::string BoxText(const NodeBox& b) {
  return absl::StrFormat("nodes (%d, %d, %d) to (%d, %d, %d)", b.lo[0], b.lo[1],
                         b.lo[2], b.hi[0], b.hi[1], b.hi[2]);
}

NodeBox Sorted(const NodeIndex& a, const NodeIndex& b) {
  NodeBox box;
  for (int d = 0; d < 3; ++d) {
    box.lo[d] = std::min(a[d], b[d]);
    box.hi[d] = std::max(a[d], b[d]);
  }
  return box;
}

// The direction in which a flat box is flat (−1 when it is not flat in
// exactly one).
int FlatDirection(const NodeBox& b) {
  int flat = -1, count = 0;
  for (int d = 0; d < 3; ++d) {
    if (b.lo[d] == b.hi[d]) {
      flat = d;
      ++count;
    }
  }
  return count == 1 ? flat : -1;
}

// Why `hole` cannot be cut out of `whole` ("" when it can).
std::string HoleProblem(const NodeBox& whole, const NodeBox& hole) {
  const int normal = FlatDirection(whole);
  if (normal < 0 || FlatDirection(hole) != normal ||
      hole.lo[normal] != whole.lo[normal]) {
    return absl::StrFormat(
        "the wall (%s) is not a rectangle of at least one "
        "cell each way on the same face as %s",
        BoxText(hole), BoxText(whole));
  }
  for (int d = 0; d < 3; ++d) {
    if (hole.lo[d] < whole.lo[d] || hole.hi[d] > whole.hi[d]) {
      return absl::StrFormat("the wall (%s) reaches outside %s", BoxText(hole),
                             BoxText(whole));
    }
  }
  return "";
}

}  // namespace

std::vector<NodeBox> BoxesAroundHole(const NodeBox& whole, const NodeBox& hole,
                                     int normal) {
  const int t1 = (normal + 1) % 3, t2 = (normal + 2) % 3;
  std::vector<NodeBox> parts;
  auto add = [&](NodeBox b) {
    if (b.hi[t1] > b.lo[t1] && b.hi[t2] > b.lo[t2]) parts.push_back(b);
  };
  NodeBox ahead = whole, behind = whole, below = whole, above = whole;
  ahead.hi[t1] = hole.lo[t1];
  behind.lo[t1] = hole.hi[t1];
  below.lo[t1] = above.lo[t1] = hole.lo[t1];
  below.hi[t1] = above.hi[t1] = hole.hi[t1];
  below.hi[t2] = hole.lo[t2];
  above.lo[t2] = hole.hi[t2];
  add(ahead);
  add(behind);
  add(below);
  add(above);
  return parts;
}

absl::StatusOr<StructuredGrid> CutWallIntoInterface(const StructuredGrid& grid,
                                                    int interface,
                                                    const NodeBox& wall,
                                                    BoundaryKind kind) {
  const std::string what = absl::StrFormat("interface %d", interface);
  if (interface < 0 || interface >= int(grid.interfaces.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: the grid has %d interfaces", what, int(grid.interfaces.size())));
  }
  const BlockInterface c = grid.interfaces[interface];
  const NodeBox side = Sorted(c.begin, c.end);
  const std::string problem = HoleProblem(side, wall);
  if (!problem.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": ", problem));
  }
  const int normal = FlatDirection(side);
  StructuredGrid out = grid;
  out.interfaces.erase(out.interfaces.begin() + interface);
  for (const NodeBox& part : BoxesAroundHole(side, wall, normal)) {
    BlockInterface piece = c;
    piece.begin = part.lo;
    piece.end = part.hi;
    piece.donor_begin = DonorNode(c, part.lo);
    piece.donor_end = DonorNode(c, part.hi);
    out.interfaces.push_back(piece);
  }
  const StructuredBlock& block = grid.blocks[c.block];
  const StructuredBlock& donor = grid.blocks[c.donor];
  const NodeBox donor_wall =
      Sorted(DonorNode(c, wall.lo), DonorNode(c, wall.hi));
  out.patches.push_back(
      PatchOfBox(c.block, block, *FaceOfBox(block, wall), wall, kind));
  out.patches.push_back(PatchOfBox(
      c.donor, donor, *FaceOfBox(donor, donor_wall), donor_wall, kind));
  return out;
}

absl::StatusOr<StructuredGrid> CutWallIntoPatch(const StructuredGrid& grid,
                                                int patch, const NodeBox& wall,
                                                BoundaryKind kind) {
  const std::string what = absl::StrFormat("patch %d", patch);
  if (patch < 0 || patch >= int(grid.patches.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: the grid has %d patches", what, int(grid.patches.size())));
  }
  const BoundaryPatch p = grid.patches[patch];
  const StructuredBlock& block = grid.blocks[p.block];
  const NodeBox whole = PatchBox(block, p);
  const std::string problem = HoleProblem(whole, wall);
  if (!problem.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": ", problem));
  }
  const int normal = FlatDirection(whole);
  StructuredGrid out = grid;
  out.patches.erase(out.patches.begin() + patch);
  for (const NodeBox& part : BoxesAroundHole(whole, wall, normal)) {
    out.patches.push_back(PatchOfBox(p.block, block, p.face, part, p.kind));
  }
  out.patches.push_back(PatchOfBox(p.block, block, p.face, wall, kind));
  return out;
}

}  // namespace dynderiv::grid
