#include "solver/grid/normal_line_mesh.h"

#include <algorithm>
#include <limits>

#include "absl/strings/str_format.h"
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

absl::StatusOr<std::vector<double>> LineDistribution(
    double length, const WallClustering& clustering,
    const std::optional<PinnedNode>& pinned, double weight) {
  if (!pinned.has_value() || weight <= 0.0) {
    return GeometricDistribution(length, clustering);
  }
  const int inner_cells = pinned->index;
  const int outer_cells = clustering.cells - inner_cells;
  if (inner_cells < 1 || outer_cells < 1 || !(pinned->distance < length)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "node %d pinned at %g from the wall does not fit a line of %d cells "
        "and length %g",
        pinned->index, pinned->distance, clustering.cells, length));
  }
  ASSIGN_OR_RETURN(auto inner,
                   GeometricDistribution(pinned->distance,
                                         {inner_cells, clustering.first_spacing,
                                          clustering.growth_limit}));
  const double last = inner[inner_cells] - inner[inner_cells - 1];
  ASSIGN_OR_RETURN(
      auto outer,
      GeometricDistribution(length - pinned->distance,
                            {outer_cells, last, clustering.growth_limit}));
  for (int k = 1; k <= outer_cells; ++k) {
    inner.push_back(pinned->distance + outer[k]);
  }
  inner.back() = length;
  if (weight >= 1.0) return inner;
  ASSIGN_OR_RETURN(auto plain, GeometricDistribution(length, clustering));
  for (size_t k = 0; k < inner.size(); ++k) {
    inner[k] = weight * inner[k] + (1.0 - weight) * plain[k];
  }
  return inner;
}

absl::StatusOr<Mesh2d> BuildNormalLineMesh(
    const std::vector<GridLine>& lines, const WallClustering& clustering,
    const std::optional<PinnedNode>& pinned) {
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
    ASSIGN_OR_RETURN(
        auto distances,
        LineDistribution(arcs[i].Total(), clustering, pinned,
                         !pinned.has_value() || pinned->weight.empty()
                             ? 1.0
                             : pinned->weight[i]));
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
