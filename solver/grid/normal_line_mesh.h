#ifndef DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_
#define DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/grid/wall_clustering.h"

namespace dynderiv::grid {

// A 2-D structured mesh (a meridian plane or a section plane): ni × nk
// points, i along the wall, k away from it, i fastest.
struct Mesh2d {
  int ni = 0, nk = 0;
  std::vector<Eigen::Vector2d> points;

  Eigen::Vector2d& at(int i, int k) { return points[i + size_t(ni) * k]; }
  const Eigen::Vector2d& at(int i, int k) const {
    return points[i + size_t(ni) * k];
  }
};

// One wall-normal grid line: it leaves `wall` along the unit `direction`
// (the surface normal, so the first cells are orthogonal to the wall) and
// ends at `outer` on the outer boundary.
struct GridLine {
  Eigen::Vector2d wall;
  Eigen::Vector2d direction;
  Eigen::Vector2d outer;
};

// Algebraic mesh of wall-normal lines. Each line is the quadratic Bézier
// curve wall → wall + (D/3)·direction → outer (D = |outer − wall|), tangent
// to `direction` at the wall; points are placed on it by exact arc length
// with the geometric wall clustering, so the first spacing is the requested
// one along every line and the growth ratio is bounded.
absl::StatusOr<Mesh2d> BuildNormalLineMesh(const std::vector<GridLine>& lines,
                                           const WallClustering& clustering);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_
