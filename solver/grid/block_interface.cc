#include "solver/grid/block_interface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "absl/strings/str_format.h"

namespace dynderiv::grid {
namespace {

NodeIndex Nodes(const StructuredBlock& b) { return {b.ni(), b.nj(), b.nk()}; }

Eigen::Vector3d PointAt(const StructuredBlock& b, const NodeIndex& n) {
  return b.Point(n[0], n[1], n[2]);
}

int Sign(int v) { return v < 0 ? -1 : 1; }

// Begin moved to the box's low corner, end to its high one.
BlockInterface Normalized(const BlockInterface& c) {
  BlockInterface n = c;
  for (int d = 0; d < 3; ++d) {
    n.begin[d] = std::min(c.begin[d], c.end[d]);
    n.end[d] = std::max(c.begin[d], c.end[d]);
  }
  n.donor_begin = DonorNode(c, n.begin);
  n.donor_end = DonorNode(c, n.end);
  return n;
}

NodeBox BoxOf(const NodeIndex& a, const NodeIndex& b) {
  NodeBox box;
  for (int d = 0; d < 3; ++d) {
    box.lo[d] = std::min(a[d], b[d]);
    box.hi[d] = std::max(a[d], b[d]);
  }
  return box;
}

std::string Side(const StructuredGrid& grid, int block, const NodeBox& box) {
  if (block < 0 || block >= int(grid.blocks.size())) {
    return absl::StrFormat("block %d", block);
  }
  auto face = FaceOfBox(grid.blocks[block], box);
  if (!face.ok()) return absl::StrFormat("block %d", block);
  return absl::StrFormat("block %d face %s", block, BlockFaceName(*face));
}

// The shortest nonzero edge between the box's nodes of `block` (infinity
// when every edge is degenerate).
double ShortestEdge(const StructuredBlock& block, const NodeBox& box) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int k = box.lo[2]; k <= box.hi[2]; ++k) {
    for (int j = box.lo[1]; j <= box.hi[1]; ++j) {
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) {
        const NodeIndex n{i, j, k};
        for (int d = 0; d < 3; ++d) {
          if (n[d] == box.hi[d]) continue;
          NodeIndex m = n;
          ++m[d];
          const double e = (PointAt(block, m) - PointAt(block, n)).norm();
          if (e > 0.0) shortest = std::min(shortest, e);
        }
      }
    }
  }
  return shortest;
}

// One block face's nodes as a 2-D array along its tangential directions.
struct FaceNodes {
  int block = 0;
  BlockFace face = BlockFace::kIMin;
  int d = 0, t1 = 1, t2 = 2;
  int na = 0, nb = 0;
  int normal_index = 0;
  double tolerance = 0.0;
  bool degenerate = false;
  Eigen::Vector3d lo, hi;  // bounding box

  NodeIndex Node(int a, int b) const {
    NodeIndex n;
    n[d] = normal_index;
    n[t1] = a;
    n[t2] = b;
    return n;
  }
};

FaceNodes DescribeFace(const StructuredGrid& grid, int b, int f,
                       double tolerance) {
  const StructuredBlock& block = grid.blocks[b];
  const NodeIndex n = Nodes(block);
  FaceNodes face;
  face.block = b;
  face.face = static_cast<BlockFace>(f);
  face.d = f / 2;
  face.t1 = (face.d + 1) % 3;
  face.t2 = (face.d + 2) % 3;
  face.na = n[face.t1];
  face.nb = n[face.t2];
  face.normal_index = f % 2 == 0 ? 0 : n[face.d] - 1;
  face.lo = face.hi = PointAt(block, face.Node(0, 0));
  double area = 0.0, extent = 0.0;
  for (int bb = 0; bb < face.nb; ++bb) {
    for (int a = 0; a < face.na; ++a) {
      const Eigen::Vector3d p = PointAt(block, face.Node(a, bb));
      face.lo = face.lo.cwiseMin(p);
      face.hi = face.hi.cwiseMax(p);
      if (a + 1 < face.na && bb + 1 < face.nb) {
        const Eigen::Vector3d c = PointAt(block, face.Node(a + 1, bb + 1));
        const Eigen::Vector3d d1 = PointAt(block, face.Node(a + 1, bb));
        const Eigen::Vector3d d2 = PointAt(block, face.Node(a, bb + 1));
        area += 0.5 * (c - p).cross(d2 - d1).norm();
      }
    }
  }
  extent = (face.hi - face.lo).norm();
  face.degenerate = !(area > 1e-12 * extent * extent);
  NodeBox box;
  box.lo = face.Node(0, 0);
  box.hi = face.Node(face.na - 1, face.nb - 1);
  face.tolerance = tolerance * ShortestEdge(block, box);
  return face;
}

// The interface when all of face `g` coincides with a part of face `f`
// (f's block the interface's block, g's the donor), if it does.
std::optional<BlockInterface> MatchInside(const StructuredGrid& grid,
                                          const FaceNodes& f,
                                          const FaceNodes& g) {
  const StructuredBlock& fb = grid.blocks[f.block];
  const StructuredBlock& gb = grid.blocks[g.block];
  const double tol = std::min(f.tolerance, g.tolerance);
  if (!std::isfinite(tol)) return std::nullopt;
  const Eigen::Vector3d g00 = PointAt(gb, g.Node(0, 0));
  for (int b0 = 0; b0 < f.nb; ++b0) {
    for (int a0 = 0; a0 < f.na; ++a0) {
      if ((PointAt(fb, f.Node(a0, b0)) - g00).norm() > tol) continue;
      for (int orientation = 0; orientation < 8; ++orientation) {
        const bool swap = orientation & 4;
        const int sa = orientation & 1 ? -1 : 1;
        const int sb = orientation & 2 ? -1 : 1;
        // g's (a, b) lands on f's (a0 + sa·a, b0 + sb·b), or with a and b
        // swapped.
        const int ga = swap ? g.nb : g.na, gbn = swap ? g.na : g.nb;
        const int a_end = a0 + sa * (ga - 1), b_end = b0 + sb * (gbn - 1);
        if (a_end < 0 || a_end >= f.na || b_end < 0 || b_end >= f.nb) {
          continue;
        }
        bool all = true;
        for (int y = 0; y < g.nb && all; ++y) {
          for (int x = 0; x < g.na && all; ++x) {
            const int fa = a0 + sa * (swap ? y : x);
            const int fbn = b0 + sb * (swap ? x : y);
            all = (PointAt(fb, f.Node(fa, fbn)) - PointAt(gb, g.Node(x, y)))
                      .norm() <= tol;
          }
        }
        if (!all) continue;
        BlockInterface c;
        c.block = f.block;
        c.donor = g.block;
        c.begin = f.Node(a0, b0);
        c.end = f.Node(a_end, b_end);
        c.donor_begin = g.Node(0, 0);
        c.donor_end = g.Node(g.na - 1, g.nb - 1);
        // f's t1 runs along g's t1 (or t2 when swapped) with sign sa.
        c.transform[f.t1] = sa * ((swap ? g.t2 : g.t1) + 1);
        c.transform[f.t2] = sb * ((swap ? g.t1 : g.t2) + 1);
        const int out_f = int(f.face) % 2 == 0 ? -1 : 1;
        const int in_g = int(g.face) % 2 == 0 ? 1 : -1;
        c.transform[f.d] = out_f * in_g * (g.d + 1);
        return Normalized(c);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

bool IsSignedPermutation(const std::array<int, 3>& t) {
  bool seen[3] = {false, false, false};
  for (int v : t) {
    const int e = std::abs(v) - 1;
    if (e < 0 || e > 2 || seen[e]) return false;
    seen[e] = true;
  }
  return true;
}

NodeIndex DonorNode(const BlockInterface& c, const NodeIndex& node) {
  NodeIndex out = c.donor_begin;
  for (int d = 0; d < 3; ++d) {
    const int e = std::abs(c.transform[d]) - 1;
    out[e] += Sign(c.transform[d]) * (node[d] - c.begin[d]);
  }
  return out;
}

BlockInterface Reversed(const BlockInterface& c) {
  BlockInterface r;
  r.block = c.donor;
  r.donor = c.block;
  for (int d = 0; d < 3; ++d) {
    const int e = std::abs(c.transform[d]) - 1;
    r.transform[e] = Sign(c.transform[d]) * (d + 1);
  }
  r.begin = c.donor_begin;
  r.end = c.donor_end;
  r.donor_begin = c.begin;
  r.donor_end = c.end;
  r.translation = -c.translation;
  return Normalized(r);
}

absl::StatusOr<BlockFace> FaceOfBox(const StructuredBlock& block,
                                    const NodeBox& box) {
  const NodeIndex n = Nodes(block);
  int face = -1, flat = 0;
  for (int d = 0; d < 3; ++d) {
    if (box.lo[d] < 0 || box.hi[d] >= n[d] || box.lo[d] > box.hi[d]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "node range [%d, %d] in direction %c is outside the block's 0 to %d",
          box.lo[d], box.hi[d], "ijk"[d], n[d] - 1));
    }
    if (box.lo[d] != box.hi[d]) continue;
    ++flat;
    if (box.lo[d] == 0) face = 2 * d;
    if (box.lo[d] == n[d] - 1) face = 2 * d + 1;
  }
  if (flat != 1 || face < 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "node range (%d, %d, %d) to (%d, %d, %d) is not a rectangle on one "
        "face of the block",
        box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]));
  }
  return static_cast<BlockFace>(face);
}

NodeBox PatchBox(const StructuredBlock& block, const BoundaryPatch& patch) {
  const NodeIndex n = Nodes(block);
  const int f = static_cast<int>(patch.face);
  const int d = f / 2, t[2] = {(d + 1) % 3, (d + 2) % 3};
  NodeBox box;
  box.lo[d] = box.hi[d] = f % 2 == 0 ? 0 : n[d] - 1;
  for (int m = 0; m < 2; ++m) {
    box.lo[t[m]] = patch.begin[m];
    box.hi[t[m]] = patch.end[m] < 0 ? n[t[m]] - 1 : patch.end[m];
  }
  return box;
}

BoundaryPatch PatchOfBox(int block_index, const StructuredBlock& block,
                         BlockFace face, const NodeBox& box,
                         BoundaryKind kind) {
  const NodeIndex n = Nodes(block);
  const int d = static_cast<int>(face) / 2, t[2] = {(d + 1) % 3, (d + 2) % 3};
  BoundaryPatch patch{block_index, face, kind};
  for (int m = 0; m < 2; ++m) {
    patch.begin[m] = box.lo[t[m]];
    patch.end[m] = box.hi[t[m]] == n[t[m]] - 1 ? -1 : box.hi[t[m]];
  }
  return patch;
}

BoundaryPatch InterfacePatch(const StructuredGrid& grid,
                             const BlockInterface& c) {
  const StructuredBlock& block = grid.blocks[c.block];
  const NodeBox box{c.begin, c.end};
  return PatchOfBox(c.block, block, *FaceOfBox(block, box), box,
                    BoundaryKind::kInterface);
}

absl::Status CheckInterface(const StructuredGrid& grid, const std::string& what,
                            BlockInterface& c, double tolerance) {
  const NodeBox box = BoxOf(c.begin, c.end);
  const NodeBox donor_box = BoxOf(c.donor_begin, c.donor_end);
  const std::string where =
      absl::StrFormat("%s (%s to %s)", what, Side(grid, c.block, box),
                      Side(grid, c.donor, donor_box));
  const auto fail = [&](const std::string& problem) {
    return absl::InvalidArgumentError(absl::StrCat(where, ": ", problem));
  };
  const int blocks = int(grid.blocks.size());
  if (c.block < 0 || c.block >= blocks || c.donor < 0 || c.donor >= blocks) {
    return fail(absl::StrFormat("the grid has blocks 0 to %d", blocks - 1));
  }
  if (!IsSignedPermutation(c.transform)) {
    return fail(absl::StrFormat(
        "transform [%d, %d, %d] is not a signed permutation of 1, 2, 3",
        c.transform[0], c.transform[1], c.transform[2]));
  }
  const StructuredBlock& block = grid.blocks[c.block];
  const StructuredBlock& donor = grid.blocks[c.donor];
  auto face = FaceOfBox(block, box);
  if (!face.ok()) return fail(std::string(face.status().message()));
  auto donor_face = FaceOfBox(donor, donor_box);
  if (!donor_face.ok()) {
    return fail(absl::StrCat("donor ", donor_face.status().message()));
  }
  const int d = static_cast<int>(*face) / 2;
  const int e = static_cast<int>(*donor_face) / 2;
  if (std::abs(c.transform[d]) - 1 != e) {
    return fail(absl::StrFormat(
        "transform [%d, %d, %d] maps the face's normal direction %c to %c, "
        "not to the donor face's normal %c",
        c.transform[0], c.transform[1], c.transform[2], "ijk"[d],
        "ijk"[std::abs(c.transform[d]) - 1], "ijk"[e]));
  }
  if (c.block == c.donor && *face == *donor_face) {
    return fail("connects a face with itself");
  }
  const int out = static_cast<int>(*face) % 2 == 0 ? -1 : 1;
  const int in = static_cast<int>(*donor_face) % 2 == 0 ? 1 : -1;
  c.transform[d] = out * in * (e + 1);
  if (DonorNode(c, c.end) != c.donor_end) {
    const NodeIndex image = DonorNode(c, c.end);
    return fail(absl::StrFormat(
        "transform [%d, %d, %d] maps the range's end to donor node (%d, %d, "
        "%d), not to the donor range's end (%d, %d, %d)",
        c.transform[0], c.transform[1], c.transform[2], image[0], image[1],
        image[2], c.donor_end[0], c.donor_end[1], c.donor_end[2]));
  }
  c = Normalized(c);
  const double tol = tolerance * ShortestEdge(block, box);
  for (int k = c.begin[2]; k <= c.end[2]; ++k) {
    for (int j = c.begin[1]; j <= c.end[1]; ++j) {
      for (int i = c.begin[0]; i <= c.end[0]; ++i) {
        const NodeIndex n{i, j, k};
        const NodeIndex m = DonorNode(c, n);
        const Eigen::Vector3d p = PointAt(block, n) + c.translation;
        const Eigen::Vector3d q = PointAt(donor, m);
        const double gap = (p - q).norm();
        if (!(gap <= tol)) {
          return fail(absl::StrFormat(
              "node (%d, %d, %d) at (%g, %g, %g) and donor node (%d, %d, %d) "
              "at (%g, %g, %g) are %g apart, more than the %g allowed (the "
              "faces do not match point for point)",
              i, j, k, p.x(), p.y(), p.z(), m[0], m[1], m[2], q.x(), q.y(),
              q.z(), gap, tol));
        }
      }
    }
  }
  return absl::OkStatus();
}

std::vector<BlockInterface> MatchBlockFaces(const StructuredGrid& grid,
                                            double tolerance) {
  std::vector<FaceNodes> faces;
  for (int b = 0; b < int(grid.blocks.size()); ++b) {
    for (int f = 0; f < 6; ++f) {
      faces.push_back(DescribeFace(grid, b, f, tolerance));
    }
  }
  std::vector<BlockInterface> found;
  for (const FaceNodes& f : faces) {
    if (f.degenerate) continue;
    for (const FaceNodes& g : faces) {
      if (g.degenerate || (&f == &g)) continue;
      if (int64_t{g.na} * g.nb > int64_t{f.na} * f.nb) continue;
      const double slack = std::min(f.tolerance, g.tolerance);
      if (((g.lo.array() < f.lo.array() - slack) ||
           (g.hi.array() > f.hi.array() + slack))
              .any()) {
        continue;
      }
      auto c = MatchInside(grid, f, g);
      if (!c) continue;
      const bool known = std::any_of(
          found.begin(), found.end(),
          [&](const auto& o) { return o == *c || o == Reversed(*c); });
      if (!known) found.push_back(*c);
    }
  }
  return found;
}

std::vector<BoundaryPatch> BlockPatches(const StructuredGrid& grid, int b) {
  std::vector<BoundaryPatch> patches;
  for (const BoundaryPatch& p : grid.patches) {
    if (p.block == b) patches.push_back(p);
  }
  for (const BlockInterface& c : grid.interfaces) {
    if (c.block == b) patches.push_back(InterfacePatch(grid, c));
    if (c.donor == b) patches.push_back(InterfacePatch(grid, Reversed(c)));
  }
  return patches;
}

std::vector<std::vector<int>> FaceCoverage(const StructuredGrid& grid) {
  std::vector<std::vector<int>> cover(6 * grid.blocks.size());
  const auto face_cells = [&](int b, int f) {
    const StructuredBlock& block = grid.blocks[b];
    const int cells[3] = {block.ni() - 1, block.nj() - 1, block.nk() - 1};
    const int d = f / 2;
    return std::array<int, 2>{cells[(d + 1) % 3], cells[(d + 2) % 3]};
  };
  for (int b = 0; b < int(grid.blocks.size()); ++b) {
    for (int f = 0; f < 6; ++f) {
      const auto n = face_cells(b, f);
      cover[6 * b + f].assign(size_t(n[0]) * n[1], 0);
    }
  }
  const auto add = [&](const BoundaryPatch& p) {
    if (p.block < 0 || p.block >= int(grid.blocks.size())) return;
    const int f = static_cast<int>(p.face);
    const auto n = face_cells(p.block, f);
    const int e1 = p.end[0] < 0 ? n[0] : std::min(p.end[0], n[0]);
    const int e2 = p.end[1] < 0 ? n[1] : std::min(p.end[1], n[1]);
    std::vector<int>& c = cover[6 * p.block + f];
    for (int b = std::max(0, p.begin[1]); b < e2; ++b) {
      for (int a = std::max(0, p.begin[0]); a < e1; ++a) {
        ++c[a + size_t(n[0]) * b];
      }
    }
  };
  for (const BoundaryPatch& p : grid.patches) add(p);
  for (const BlockInterface& c : grid.interfaces) {
    add(InterfacePatch(grid, c));
    add(InterfacePatch(grid, Reversed(c)));
  }
  return cover;
}

}  // namespace dynderiv::grid
