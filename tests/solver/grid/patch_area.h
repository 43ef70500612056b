#ifndef DYNDERIV_TESTS_SOLVER_GRID_PATCH_AREA_H_
#define DYNDERIV_TESTS_SOLVER_GRID_PATCH_AREA_H_

#include <Eigen/Geometry>

#include "solver/grid/block_interface.h"

namespace dynderiv::grid::testing {

// The area of a patch's faces, each quad's as half its diagonals' cross
// product (exact for planar quads).
inline double PatchArea(const StructuredGrid& g, const BoundaryPatch& p) {
  const StructuredBlock& b = g.blocks[p.block];
  const NodeBox box = PatchBox(b, p);
  const int d = static_cast<int>(p.face) / 2, t1 = (d + 1) % 3,
            t2 = (d + 2) % 3;
  const auto at = [&](const NodeIndex& x) { return b.Point(x[0], x[1], x[2]); };
  double area = 0.0;
  for (int m = box.lo[t2]; m < box.hi[t2]; ++m) {
    for (int l = box.lo[t1]; l < box.hi[t1]; ++l) {
      NodeIndex n = box.lo;
      n[t1] = l;
      n[t2] = m;
      NodeIndex a = n, c = n, q = n;
      ++a[t1];
      ++c[t2];
      ++q[t1];
      ++q[t2];
      area += 0.5 * ((at(q) - at(n)).cross(at(c) - at(a))).norm();
    }
  }
  return area;
}

}  // namespace dynderiv::grid::testing

#endif  // DYNDERIV_TESTS_SOLVER_GRID_PATCH_AREA_H_
