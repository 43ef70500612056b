#include "solver/grid/normal_line_mesh.h"

#include <algorithm>
#include <limits>

#include "solver/numerics/arc_length.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

constexpr int kArcIntervals = 16;
constexpr int kArcPieces = 2;

struct QuadraticBezier {
  Eigen::Vector2d p0, p1, p2;

  Eigen::Vector2d operator()(double t) const {
    const double s = 1.0 - t;
    return s * s * p0 + 2.0 * s * t * p1 + t * t * p2;
  }
  double Speed(double t) const {
    return (2.0 * (1.0 - t) * (p1 - p0) + 2.0 * t * (p2 - p1)).norm();
  }
};

}  // namespace

absl::StatusOr<Mesh2d> BuildNormalLineMesh(const std::vector<GridLine>& lines,
                                           const WallClustering& clustering) {
  Mesh2d mesh;
  mesh.ni = static_cast<int>(lines.size());
  mesh.nk = clustering.cells + 1;
  mesh.points.resize(size_t(mesh.ni) * mesh.nk);
  std::vector<double> breakpoints;
  for (int m = 0; m <= kArcIntervals; ++m) {
    breakpoints.push_back(static_cast<double>(m) / kArcIntervals);
  }
  std::vector<QuadraticBezier> curves;
  std::vector<numerics::ArcLengthTable> arcs;
  double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (const GridLine& line : lines) {
    const double reach = (line.outer - line.wall).norm();
    curves.push_back(
        {line.wall, line.wall + (reach / 3.0) * line.direction, line.outer});
    const QuadraticBezier& curve = curves.back();
    arcs.emplace_back([curve](double t) { return curve.Speed(t); }, breakpoints,
                      kArcPieces);
    shortest = std::min(shortest, arcs.back().Total());
    longest = std::max(longest, arcs.back().Total());
  }
  // The extreme lines first, so that an error states what fits every line.
  for (double length : {shortest, longest}) {
    if (auto d = GeometricDistribution(length, clustering); !d.ok()) {
      return d.status();
    }
  }
  for (int i = 0; i < mesh.ni; ++i) {
    ASSIGN_OR_RETURN(auto distances,
                     GeometricDistribution(arcs[i].Total(), clustering));
    for (int k = 0; k < mesh.nk; ++k) {
      mesh.at(i, k) = curves[i](arcs[i].ParameterAt((distances)[k]));
    }
    // The ends exactly: the wall point on the body, the outer point on the
    // outer boundary, without the Bézier sum's round-off.
    mesh.at(i, 0) = lines[i].wall;
    mesh.at(i, mesh.nk - 1) = lines[i].outer;
  }
  return mesh;
}

}  // namespace dynderiv::grid
