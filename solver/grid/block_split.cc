#include "solver/grid/block_split.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/grid/block_interface.h"

namespace dynderiv::grid {
namespace {

NodeIndex Nodes(const StructuredBlock& b) { return {b.ni(), b.nj(), b.nk()}; }

// Nodes `lo` to `hi` of direction d of `block` (inclusive) as a block.
StructuredBlock Slab(const StructuredBlock& block, int d, int lo, int hi) {
  NodeIndex n = Nodes(block);
  n[d] = hi - lo + 1;
  StructuredBlock slab(n[0], n[1], n[2]);
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        NodeIndex from{i, j, k};
        from[d] += lo;
        slab.SetPoint(i, j, k, block.Point(from[0], from[1], from[2]));
      }
    }
  }
  return slab;
}

// The parts of a flat box on block b below and above node `at` of
// direction d, each with the block it lands in and in that block's
// indices; parts without cells are left out.
struct BoxPart {
  int block;
  NodeBox box;       // in the part's block
  NodeBox original;  // in block b
};

std::vector<BoxPart> SplitBox(const NodeBox& box, int b, int upper, int d,
                              int at) {
  std::vector<BoxPart> parts;
  // A box on a face normal to d goes whole to the block that face is on.
  const bool normal = box.lo[d] == box.hi[d];
  if (normal ? box.lo[d] == 0 : box.lo[d] < at) {
    NodeBox o = box;
    if (!normal) o.hi[d] = std::min(box.hi[d], at);
    parts.push_back({b, o, o});
  }
  if (normal ? box.lo[d] != 0 : box.hi[d] > at) {
    NodeBox o = box;
    if (!normal) o.lo[d] = std::max(box.lo[d], at);
    NodeBox shifted = o;
    shifted.lo[d] -= at;
    shifted.hi[d] -= at;
    parts.push_back({upper, shifted, o});
  }
  return parts;
}

// The interface's block side cut as SplitBox cuts it.
std::vector<BlockInterface> SplitSide(const BlockInterface& c, int b, int upper,
                                      int d, int at) {
  std::vector<BlockInterface> out;
  for (const BoxPart& part : SplitBox({c.begin, c.end}, b, upper, d, at)) {
    BlockInterface piece = c;
    piece.block = part.block;
    piece.begin = part.box.lo;
    piece.end = part.box.hi;
    piece.donor_begin = DonorNode(c, part.original.lo);
    piece.donor_end = DonorNode(c, part.original.hi);
    out.push_back(piece);
  }
  return out;
}

// Each periodic patch of block b on the low face of direction d, with its
// partner on the high face, as an interface from the high face to the low.
void PeriodicToInterfaces(StructuredGrid& g, int b, int d) {
  const StructuredBlock& block = g.blocks[b];
  const NodeIndex n = Nodes(block);
  std::vector<BoundaryPatch> kept;
  for (const BoundaryPatch& p : g.patches) {
    const int f = static_cast<int>(p.face);
    if (p.block != b || p.kind != BoundaryKind::kPeriodic || f / 2 != d) {
      kept.push_back(p);
      continue;
    }
    if (f % 2 == 1) continue;  // the low face's patch makes the interface
    const NodeBox low = PatchBox(block, p);
    BlockInterface c;
    c.block = b;
    c.donor = b;
    c.begin = low.lo;
    c.end = low.hi;
    c.begin[d] = c.end[d] = n[d] - 1;
    c.donor_begin = low.lo;
    c.donor_end = low.hi;
    c.translation =
        block.Point(c.donor_begin[0], c.donor_begin[1], c.donor_begin[2]) -
        block.Point(c.begin[0], c.begin[1], c.begin[2]);
    g.interfaces.push_back(c);
  }
  g.patches = std::move(kept);
}

using Matrix = std::array<std::array<int, 3>, 3>;

// M[e][d] = sign(t[d]) where e = |t[d]| − 1.
Matrix MatrixOf(const std::array<int, 3>& t) {
  Matrix m{};
  for (int d = 0; d < 3; ++d) m[std::abs(t[d]) - 1][d] = t[d] < 0 ? -1 : 1;
  return m;
}

std::array<int, 3> TransformOf(const Matrix& m) {
  std::array<int, 3> t{};
  for (int d = 0; d < 3; ++d) {
    for (int e = 0; e < 3; ++e) {
      if (m[e][d] != 0) t[d] = m[e][d] * (e + 1);
    }
  }
  return t;
}

Matrix Product(const Matrix& a, const Matrix& b) {
  Matrix p{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      for (int m = 0; m < 3; ++m) p[r][c] += a[r][m] * b[m][c];
    }
  }
  return p;
}

Matrix Transposed(const Matrix& a) {
  Matrix t{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t[r][c] = a[c][r];
  }
  return t;
}

}  // namespace

StructuredGrid PeriodicPatchesAsInterfaces(StructuredGrid grid) {
  for (int b = 0; b < int(grid.blocks.size()); ++b) {
    for (int d = 0; d < 3; ++d) PeriodicToInterfaces(grid, b, d);
  }
  return grid;
}

StructuredGrid SeamInterfacesAsPeriodicPatches(StructuredGrid grid) {
  std::vector<BlockInterface> kept;
  for (const BlockInterface& c : grid.interfaces) {
    const StructuredBlock& block = grid.blocks[c.block];
    const NodeIndex n = Nodes(block);
    int d = -1;
    for (int m = 0; m < 3; ++m) {
      if (c.begin[m] == c.end[m]) d = m;
    }
    bool seam = c.block == c.donor && d >= 0 &&
                c.transform == std::array<int, 3>{1, 2, 3};
    for (int m = 0; m < 3 && seam; ++m) {
      if (m == d) {
        // One end of direction d to the other.
        seam = std::min(c.begin[m], c.donor_begin[m]) == 0 &&
               std::max(c.begin[m], c.donor_begin[m]) == n[m] - 1;
      } else {
        seam = c.begin[m] == 0 && c.end[m] == n[m] - 1 &&
               c.donor_begin[m] == 0 && c.donor_end[m] == n[m] - 1;
      }
    }
    if (!seam) {
      kept.push_back(c);
      continue;
    }
    grid.patches.push_back(
        {c.block, static_cast<BlockFace>(2 * d), BoundaryKind::kPeriodic});
    grid.patches.push_back(
        {c.block, static_cast<BlockFace>(2 * d + 1), BoundaryKind::kPeriodic});
  }
  grid.interfaces = std::move(kept);
  return grid;
}

std::vector<std::array<int, 3>> RightHandedTransforms() {
  std::vector<std::array<int, 3>> out;
  std::array<int, 3> p{1, 2, 3};
  do {
    for (int s = 0; s < 8; ++s) {
      const std::array<int, 3> t{(s & 1 ? -1 : 1) * p[0],
                                 (s & 2 ? -1 : 1) * p[1],
                                 (s & 4 ? -1 : 1) * p[2]};
      if (TransformDeterminant(t) == 1) out.push_back(t);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return out;
}

int TransformDeterminant(const std::array<int, 3>& t) {
  const Matrix m = MatrixOf(t);
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

absl::StatusOr<StructuredGrid> SplitBlock(const StructuredGrid& grid, int b,
                                          int d, int at) {
  if (b < 0 || b >= int(grid.blocks.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "block %d: the grid has blocks 0 to %d", b, grid.blocks.size() - 1));
  }
  if (d < 0 || d > 2) {
    return absl::InvalidArgumentError(
        absl::StrFormat("direction %d: need 0 (i), 1 (j) or 2 (k)", d));
  }
  const NodeIndex n = Nodes(grid.blocks[b]);
  if (at <= 0 || at >= n[d] - 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "node %d of direction %c: need 0 < node < %d", at, "ijk"[d], n[d] - 1));
  }
  StructuredGrid g = grid;
  PeriodicToInterfaces(g, b, d);
  const int upper = int(g.blocks.size());
  const StructuredBlock whole = g.blocks[b];
  g.blocks[b] = Slab(whole, d, 0, at);
  g.blocks.push_back(Slab(whole, d, at, n[d] - 1));

  std::vector<BoundaryPatch> patches;
  for (const BoundaryPatch& p : g.patches) {
    if (p.block != b) {
      patches.push_back(p);
      continue;
    }
    for (const BoxPart& part : SplitBox(PatchBox(whole, p), b, upper, d, at)) {
      patches.push_back(PatchOfBox(part.block, g.blocks[part.block], p.face,
                                   part.box, p.kind));
    }
  }
  g.patches = std::move(patches);

  // The block sides first; then the donor sides still in the whole
  // block's indices, each seen from its donor.
  std::vector<std::pair<BlockInterface, bool>> pending;  // donor still whole
  for (const BlockInterface& c : g.interfaces) {
    if (c.block != b) {
      pending.push_back({c, c.donor == b});
      continue;
    }
    for (const BlockInterface& piece : SplitSide(c, b, upper, d, at)) {
      pending.push_back({piece, c.donor == b});
    }
  }
  g.interfaces.clear();
  for (const auto& [c, donor_whole] : pending) {
    if (!donor_whole) {
      g.interfaces.push_back(c);
      continue;
    }
    for (const BlockInterface& piece :
         SplitSide(Reversed(c), b, upper, d, at)) {
      g.interfaces.push_back(Reversed(piece));
    }
  }
  BlockInterface cut;
  cut.block = b;
  cut.donor = upper;
  cut.begin = {0, 0, 0};
  cut.begin[d] = at;
  cut.end = {n[0] - 1, n[1] - 1, n[2] - 1};
  cut.end[d] = at;
  cut.donor_begin = {0, 0, 0};
  cut.donor_end = cut.end;
  cut.donor_end[d] = 0;
  g.interfaces.push_back(cut);
  return g;
}

absl::StatusOr<StructuredGrid> ReindexBlock(const StructuredGrid& grid, int b,
                                            const std::array<int, 3>& t) {
  if (b < 0 || b >= int(grid.blocks.size())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "block %d: the grid has blocks 0 to %d", b, grid.blocks.size() - 1));
  }
  if (!IsSignedPermutation(t)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transform [%d, %d, %d] is not a signed permutation of 1, 2, 3", t[0],
        t[1], t[2]));
  }
  const StructuredBlock& old = grid.blocks[b];
  const NodeIndex n = Nodes(old);
  const Matrix m = MatrixOf(t);
  // new = M·old + offset, every new index from 0.
  NodeIndex offset{0, 0, 0}, size{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const int e = std::abs(t[d]) - 1;
    size[e] = n[d];
    if (t[d] < 0) offset[e] = n[d] - 1;
  }
  const auto map = [&](const NodeIndex& x) {
    NodeIndex y = offset;
    for (int e = 0; e < 3; ++e) {
      for (int d = 0; d < 3; ++d) y[e] += m[e][d] * x[d];
    }
    return y;
  };
  StructuredBlock block(size[0], size[1], size[2]);
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const NodeIndex y = map({i, j, k});
        block.SetPoint(y[0], y[1], y[2], old.Point(i, j, k));
      }
    }
  }
  const auto map_box = [&](const NodeBox& box) {
    const NodeIndex a = map(box.lo), c = map(box.hi);
    NodeBox out;
    for (int e = 0; e < 3; ++e) {
      out.lo[e] = std::min(a[e], c[e]);
      out.hi[e] = std::max(a[e], c[e]);
    }
    return out;
  };
  StructuredGrid g = grid;
  g.blocks[b] = block;
  for (BoundaryPatch& p : g.patches) {
    if (p.block != b) continue;
    const NodeBox box = map_box(PatchBox(old, p));
    p = PatchOfBox(b, block, *FaceOfBox(block, box), box, p.kind);
  }
  // An interface side on b: donor = T·(old − begin) + donor_begin with
  // old = M⁻¹·(new − offset), so its transform becomes T·Mᵀ from the new
  // begin.
  const auto reindex_side = [&](const BlockInterface& c) {
    BlockInterface r = c;
    r.begin = map(c.begin);
    r.end = map(c.end);
    r.transform = TransformOf(Product(MatrixOf(c.transform), Transposed(m)));
    BlockInterface normal = r;
    for (int e = 0; e < 3; ++e) {
      normal.begin[e] = std::min(r.begin[e], r.end[e]);
      normal.end[e] = std::max(r.begin[e], r.end[e]);
    }
    normal.donor_begin = DonorNode(r, normal.begin);
    normal.donor_end = DonorNode(r, normal.end);
    return normal;
  };
  for (BlockInterface& c : g.interfaces) {
    if (c.block == b) c = reindex_side(c);
    if (c.donor == b) c = Reversed(reindex_side(Reversed(c)));
  }
  return g;
}

}  // namespace dynderiv::grid
