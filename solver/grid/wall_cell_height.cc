#include "solver/grid/wall_cell_height.h"

#include <array>
#include <cstdint>
#include <vector>

#include "solver/grid/block_metrics.h"

namespace dynderiv::grid {

WallCellHeight LargestWallCellHeight(const StructuredGrid& grid) {
  WallCellHeight out;
  std::vector<BlockMetrics> metrics(grid.blocks.size());
  std::vector<bool> computed(grid.blocks.size(), false);
  for (const BoundaryPatch& patch : grid.patches) {
    if (patch.kind != BoundaryKind::kWall) continue;
    const size_t b = static_cast<size_t>(patch.block);
    if (!computed[b]) {
      metrics[b] = ComputeMetrics(grid.blocks[b]);
      computed[b] = true;
    }
    const BlockMetrics& m = metrics[b];
    const int face = static_cast<int>(patch.face);
    const int d = face / 2;
    const bool max_side = face % 2 == 1;
    const int cells[3] = {m.ci, m.cj, m.ck};
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    const int a1 = patch.end[0] < 0 ? cells[t1] : patch.end[0];
    const int b1 = patch.end[1] < 0 ? cells[t2] : patch.end[1];
    for (int bb = patch.begin[1]; bb < b1; ++bb) {
      for (int a = patch.begin[0]; a < a1; ++a) {
        std::array<int, 3> ijk;
        ijk[t1] = a;
        ijk[t2] = bb;
        ijk[d] = max_side ? cells[d] - 1 : 0;
        std::array<int, 3> f = ijk;
        if (max_side) f[d] = cells[d];
        const std::vector<Eigen::Vector3d>& areas =
            d == 0 ? m.i_face_area : (d == 1 ? m.j_face_area : m.k_face_area);
        const int64_t fi = d == 0   ? m.IFace(f[0], f[1], f[2])
                           : d == 1 ? m.JFace(f[0], f[1], f[2])
                                    : m.KFace(f[0], f[1], f[2]);
        const double area = areas[fi].norm();
        if (!(area > 0.0)) continue;
        const double h = m.volume[m.Cell(ijk[0], ijk[1], ijk[2])] / area;
        ++out.wall_faces;
        if (out.wall_faces == 1 || h > out.max) {
          out.max = h;
          out.block = patch.block;
          out.cell = ijk;
        }
      }
    }
  }
  return out;
}

}  // namespace dynderiv::grid
