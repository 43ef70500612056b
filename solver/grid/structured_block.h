#ifndef DYNDERIV_SOLVER_GRID_STRUCTURED_BLOCK_H_
#define DYNDERIV_SOLVER_GRID_STRUCTURED_BLOCK_H_

#include <Eigen/Core>
#include <array>
#include <cassert>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/grid/boundary_kind.h"

namespace dynderiv::grid {

// The nodes of one structured block: ni × nj × nk points, i varying fastest
// (the Plot3D order), coordinates stored as three arrays (x, y, z) so that
// file I/O and the metric loops stream through contiguous memory.
// Cells are (ni − 1) × (nj − 1) × (nk − 1).
class StructuredBlock {
 public:
  StructuredBlock() = default;
  // REQUIRES: ni, nj, nk >= 2.
  StructuredBlock(int ni, int nj, int nk);

  int ni() const { return ni_; }
  int nj() const { return nj_; }
  int nk() const { return nk_; }
  int64_t PointCount() const { return int64_t{ni_} * nj_ * nk_; }
  int64_t CellCount() const { return int64_t{ni_ - 1} * (nj_ - 1) * (nk_ - 1); }

  int64_t Index(int i, int j, int k) const {
    assert(i >= 0 && i < ni_ && j >= 0 && j < nj_ && k >= 0 && k < nk_);
    return i + int64_t{ni_} * (j + int64_t{nj_} * k);
  }
  Eigen::Vector3d Point(int i, int j, int k) const {
    const int64_t n = Index(i, j, k);
    return {x_[n], y_[n], z_[n]};
  }
  void SetPoint(int i, int j, int k, const Eigen::Vector3d& p) {
    const int64_t n = Index(i, j, k);
    x_[n] = p.x();
    y_[n] = p.y();
    z_[n] = p.z();
  }

  std::vector<double>& x() { return x_; }
  std::vector<double>& y() { return y_; }
  std::vector<double>& z() { return z_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }

  friend bool operator==(const StructuredBlock&,
                         const StructuredBlock&) = default;

 private:
  int ni_ = 0, nj_ = 0, nk_ = 0;
  std::vector<double> x_, y_, z_;
};

// The six faces of a block, in the order of the case spec's BoundaryPatch.
enum class BlockFace { kIMin, kIMax, kJMin, kJMax, kKMin, kKMax };

const char* BlockFaceName(BlockFace face);  // "i_min", …

// A boundary condition on a block face, whole or over a range of its cells:
// [begin, end) of the cell indices along the face's two tangential
// directions, in index order ((j, k) on an i face, (k, i) on a j face,
// (i, j) on a k face); an end of −1 runs to the face's edge. The patches
// of a face must cover it without overlap (the flat plate's k_min face:
// symmetry ahead of the leading edge, wall behind it).
struct BoundaryPatch {
  int block = 0;
  BlockFace face = BlockFace::kIMin;
  BoundaryKind kind = BoundaryKind::kWall;
  std::array<int, 2> begin{0, 0};
  std::array<int, 2> end{-1, -1};

  friend bool operator==(const BoundaryPatch&, const BoundaryPatch&) = default;
};

// 0-based node indices (i, j, k) of a block.
using NodeIndex = std::array<int, 3>;

// A 1-to-1 point-matched connection between a rectangle of nodes on a face
// of `block` and one on a face of `donor` (the same block for a periodic
// seam or an O-grid cut): CGNS's GridConnectivity1to1, in 0-based node
// indices with both corners inclusive. `begin` <= `end` in every direction
// and equal in the face's normal one; `donor_begin` and `donor_end` are
// their images, so they may run backwards. `transform` is CGNS's: entry d
// is ±(e + 1) when index direction d of the block runs along direction e of
// the donor, the same way (+) or the opposite way (−); the map is
//   donor_node = T·(node − begin) + donor_begin,  T[e][d] = sign(t[d])·δ(e,
//   |t[d]| − 1),
// linear beyond the range too, so the nodes past the block's face are the
// donor's inside ones (the normal entry's sign makes it so). Each
// connection is held once; the solver fills the ghosts of both sides.
struct BlockInterface {
  int block = 0;
  NodeIndex begin{0, 0, 0}, end{0, 0, 0};
  int donor = 0;
  NodeIndex donor_begin{0, 0, 0}, donor_end{0, 0, 0};
  std::array<int, 3> transform{1, 2, 3};
  // A translational periodic connection: the donor's nodes are the block's
  // moved by this (CGNS's Periodic Translation); zero for abutting blocks.
  // The state is copied as it is (no rotation: rotational periodicity is
  // not supported).
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  friend bool operator==(const BlockInterface&,
                         const BlockInterface&) = default;
};

// A multi-block structured grid with the boundary conditions of its faces
// and the connections between its blocks: every cell of every block face is
// covered by exactly one patch or one side of one interface.
struct StructuredGrid {
  std::vector<StructuredBlock> blocks;
  std::vector<BoundaryPatch> patches;
  std::vector<BlockInterface> interfaces;

  int64_t CellCount() const;
  int64_t PointCount() const;
};

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_STRUCTURED_BLOCK_H_
