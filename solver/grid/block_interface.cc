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

// The interface where face `g` coincides node for node with face `f` over
// a rectangle of at least one cell each way (f's block the interface's
// block, g's the donor), if they do anywhere. Each node of g that
// coincides with a node of f proposes, with each of the 8 ways the two
// faces' index directions can line up, a map of g's nodes onto f's; the
// first whose whole overlap coincides is the interface.
std::optional<BlockInterface> MatchOverlap(const StructuredGrid& grid,
                                           const FaceNodes& f,
                                           const FaceNodes& g) {
  const StructuredBlock& fb = grid.blocks[f.block];
  const StructuredBlock& gb = grid.blocks[g.block];
  const double tol = std::min(f.tolerance, g.tolerance);
  if (!std::isfinite(tol)) return std::nullopt;
  // f's nodes by x, for the coincidence search.
  std::vector<std::pair<double, int>> by_x;
  by_x.reserve(size_t(f.na) * f.nb);
  for (int b = 0; b < f.nb; ++b) {
    for (int a = 0; a < f.na; ++a) {
      by_x.push_back({PointAt(fb, f.Node(a, b)).x(), a + f.na * b});
    }
  }
  std::sort(by_x.begin(), by_x.end());
  const auto coincide = [&](int fa, int fbn, int x, int y) {
    return (PointAt(fb, f.Node(fa, fbn)) - PointAt(gb, g.Node(x, y))).norm() <=
           tol;
  };
  for (int y0 = 0; y0 < g.nb; ++y0) {
    for (int x0 = 0; x0 < g.na; ++x0) {
      const Eigen::Vector3d q = PointAt(gb, g.Node(x0, y0));
      auto it = std::lower_bound(by_x.begin(), by_x.end(),
                                 std::make_pair(q.x() - tol, -1));
      for (; it != by_x.end() && it->first <= q.x() + tol; ++it) {
        const int a0 = it->second % f.na, b0 = it->second / f.na;
        if (!coincide(a0, b0, x0, y0)) continue;
        for (int orientation = 0; orientation < 8; ++orientation) {
          const bool swap = orientation & 4;
          const int sa = orientation & 1 ? -1 : 1;
          const int sb = orientation & 2 ? -1 : 1;
          // g's (x, y) lands on f's (a0 + sa·(x − x0), b0 + sb·(y − y0)),
          // with x and y swapped when `swap`.
          const auto to_f = [&](int x, int y) {
            const int u = swap ? y - y0 : x - x0, v = swap ? x - x0 : y - y0;
            return std::array<int, 2>{a0 + sa * u, b0 + sb * v};
          };
          // The overlap in g's indices: g's range within f's.
          int lo[2] = {0, 0}, hi[2] = {g.na - 1, g.nb - 1};
          for (int m = 0; m < 2; ++m) {
            // g's direction m runs along f's direction (m ^ swap).
            const int fd = swap ? 1 - m : m;
            const int s_m = fd == 0 ? sa : sb;
            const int origin = fd == 0 ? a0 : b0;
            const int g0 = m == 0 ? x0 : y0;
            const int f_extent = fd == 0 ? f.na : f.nb;
            // f index = origin + s_m·(g index − g0) within [0, f_extent).
            const int at_lo = g0 + (s_m > 0 ? -origin : origin - f_extent + 1);
            const int at_hi = g0 + (s_m > 0 ? f_extent - 1 - origin : origin);
            lo[m] = std::max(lo[m], at_lo);
            hi[m] = std::min(hi[m], at_hi);
          }
          if (hi[0] <= lo[0] || hi[1] <= lo[1]) continue;
          bool all = true;
          for (int y = lo[1]; y <= hi[1] && all; ++y) {
            for (int x = lo[0]; x <= hi[0] && all; ++x) {
              const auto ab = to_f(x, y);
              all = coincide(ab[0], ab[1], x, y);
            }
          }
          if (!all) continue;
          const auto begin = to_f(lo[0], lo[1]);
          const auto end = to_f(hi[0], hi[1]);
          BlockInterface c;
          c.block = f.block;
          c.donor = g.block;
          c.begin = f.Node(begin[0], begin[1]);
          c.end = f.Node(end[0], end[1]);
          c.donor_begin = g.Node(lo[0], lo[1]);
          c.donor_end = g.Node(hi[0], hi[1]);
          // f's t1 runs along g's t1 (t2 when swapped) with sign sa.
          c.transform[f.t1] = sa * ((swap ? g.t2 : g.t1) + 1);
          c.transform[f.t2] = sb * ((swap ? g.t1 : g.t2) + 1);
          const int out_f = int(f.face) % 2 == 0 ? -1 : 1;
          const int in_g = int(g.face) % 2 == 0 ? 1 : -1;
          c.transform[f.d] = out_f * in_g * (g.d + 1);
          return Normalized(c);
        }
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
      const double slack = std::min(f.tolerance, g.tolerance);
      if (((g.hi.array() < f.lo.array() - slack) ||
           (g.lo.array() > f.hi.array() + slack))
              .any()) {
        continue;  // the bounding boxes do not meet
      }
      auto c = MatchOverlap(grid, f, g);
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
