#ifndef DYNDERIV_SOLVER_GRID_BLOCK_METRICS_H_
#define DYNDERIV_SOLVER_GRID_BLOCK_METRICS_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// Finite-volume metrics of one block (cell-centred scheme).
//
// A face's area vector is half the cross product of its diagonals, which is
// the exact vector area of the bilinear face through its four nodes; the six
// vectors of a cell therefore close to round-off, and a face whose nodes
// collapse pairwise (the axis) has exactly zero area. The volume is
// (1/3)·Σ S·x_f over the six faces (the divergence theorem, exact for the
// trilinear hexahedron), the cell centre the mean of its eight nodes.
//
// Face vectors point towards increasing index. Storage: cells (ci, cj, ck) =
// (ni−1, nj−1, nk−1), i fastest; i-faces ni × cj × ck, j-faces ci × nj × ck,
// k-faces ci × cj × nk, each i fastest.
struct BlockMetrics {
  int ci = 0, cj = 0, ck = 0;
  std::vector<double> volume;
  std::vector<Eigen::Vector3d> cell_centre;
  std::vector<Eigen::Vector3d> i_face_area, j_face_area, k_face_area;
  std::vector<Eigen::Vector3d> i_face_centre, j_face_centre, k_face_centre;

  int64_t Cell(int i, int j, int k) const {
    return i + int64_t{ci} * (j + int64_t{cj} * k);
  }
  int64_t IFace(int i, int j, int k) const {
    return i + int64_t{ci + 1} * (j + int64_t{cj} * k);
  }
  int64_t JFace(int i, int j, int k) const {
    return i + int64_t{ci} * (j + int64_t{cj + 1} * k);
  }
  int64_t KFace(int i, int j, int k) const {
    return i + int64_t{ci} * (j + int64_t{cj} * k);
  }
  int64_t CellCount() const { return int64_t{ci} * cj * ck; }

  // Σ of the six outward face vectors of cell (i, j, k): zero to round-off.
  Eigen::Vector3d ClosureError(int i, int j, int k) const;
};

BlockMetrics ComputeMetrics(const StructuredBlock& block);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_BLOCK_METRICS_H_
