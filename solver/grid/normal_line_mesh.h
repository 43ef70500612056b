#ifndef DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_
#define DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_

#include <Eigen/Core>
#include <optional>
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

// A node held at one distance from the wall (a fin's tip on the radial
// lines it stands on): node `index` at arc length `distance` on the lines
// of weight 1. Each line's nodes are the weighted mean of the plain
// clustering's and the pinned one's, so that the pin fades out smoothly
// over the lines of weight between 1 and 0 (its own weight per line; none
// given: 1 on every line).
struct PinnedNode {
  int index = 0;
  double distance = 0.0;
  std::vector<double> weight;
};

// Algebraic mesh of wall-normal lines. Each line is the quadratic Bézier
// curve wall → wall + (D/3)·direction → outer (D = |outer − wall|), tangent
// to `direction` at the wall; points are placed on it by exact arc length
// with the geometric wall clustering, so the first spacing is the requested
// one along every line and the growth ratio is bounded. With a pinned node
// the line is clustered in two pieces: from the wall to the node as the
// clustering says, and beyond it from the inner piece's last spacing, each
// at its own ratio within the limit, blended with the plain clustering by
// the line's weight.
absl::StatusOr<Mesh2d> BuildNormalLineMesh(
    const std::vector<GridLine>& lines, const WallClustering& clustering,
    const std::optional<PinnedNode>& pinned = std::nullopt);

// The distances from the wall of the nodes of a line (GeometricDistribution,
// blended with weight `weight` with the two pieces about a pinned node).
// INVALID_ARGUMENT as that function's, or naming the pinned node where a
// piece cannot be filled.
absl::StatusOr<std::vector<double>> LineDistribution(
    double length, const WallClustering& clustering,
    const std::optional<PinnedNode>& pinned, double weight);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_NORMAL_LINE_MESH_H_
