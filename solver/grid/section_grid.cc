#include "solver/grid/section_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/grid/elliptic_smoothing.h"
#include "solver/grid/normal_line_mesh.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

constexpr double kDefaultFarFieldChords = 10.0;
constexpr double kSpan = 1.0;
// Near a sharp edge the line directions fan from the surface normal into the
// edge's bisector over this much of the contour parameter on either side;
// without it the lines next to a thin trailing edge leave at 90° to the
// edge line and the cells between them degenerate.
constexpr double kEdgeFan = 0.08;

double SmoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

absl::StatusOr<StructuredGrid> GenerateSectionGrid(
    const geometry::SectionShape& section, const SectionGridOptions& options) {
  // The options carry no defaults (spec:: fills them): catch one left out.
  if (options.around < 4 || options.normal < 2 ||
      !(options.wall_spacing > 0.0) || !(options.growth_limit > 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "section grid options: around %d (>= 4), normal %d (>= 2), "
        "wall_spacing %g (> 0), growth_limit %g (> 1)",
        options.around, options.normal, options.wall_spacing,
        options.growth_limit));
  }
  const double chord = section.Chord();
  const double radius = options.far_field_radius > 0.0
                            ? options.far_field_radius
                            : kDefaultFarFieldChords * chord;
  if (radius <= chord) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "grid.outer_distance: a far-field radius of %g must exceed the chord "
        "%g (it is measured from mid-chord)",
        radius, chord));
  }
  const int n = options.around;
  std::vector<geometry::ContourPoint> contour(n);
  std::vector<double> arc(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    contour[i] = section.AtParameter(static_cast<double>(i) / n);
    if (i > 0) {
      arc[i] = arc[i - 1] + std::hypot(contour[i].x - contour[i - 1].x,
                                       contour[i].y - contour[i - 1].y);
    }
  }
  arc[n] = arc[n - 1] + std::hypot(contour[0].x - contour[n - 1].x,
                                   contour[0].y - contour[n - 1].y);

  const geometry::ContourPoint trailing = section.AtParameter(0.0);
  const geometry::ContourPoint leading = section.AtParameter(0.5);
  std::vector<GridLine> lines(n + 1);
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / n;
    const double phi = 2.0 * std::numbers::pi * arc[i] / arc[n];
    lines[i].wall = {contour[i].x, contour[i].y};
    Eigen::Vector2d direction(contour[i].normal_x, contour[i].normal_y);
    const auto fan = [&](const geometry::ContourPoint& edge, double distance) {
      const double w = 1.0 - SmoothStep(distance / kEdgeFan);
      direction = ((1.0 - w) * direction +
                   w * Eigen::Vector2d(edge.normal_x, edge.normal_y))
                      .normalized();
    };
    fan(trailing, std::min(u, 1.0 - u));
    if (!section.RoundLeadingEdge()) fan(leading, std::abs(u - 0.5));
    lines[i].direction = direction;
    lines[i].outer = {0.5 * chord + radius * std::cos(phi),
                      radius * std::sin(phi)};
  }
  lines[0].outer = {0.5 * chord + radius, 0.0};
  lines[n] = lines[0];
  const WallClustering clustering{options.normal, options.wall_spacing,
                                  options.growth_limit};
  ASSIGN_OR_RETURN(auto mesh, BuildNormalLineMesh(lines, clustering));
  if (options.smoothing_iterations > 0) {
    RETURN_IF_ERROR(SmoothMesh(options.smoothing_iterations, clustering,
                               /*periodic_i=*/true, &mesh));
  }

  StructuredGrid grid;
  grid.blocks.emplace_back(mesh.ni, 2, mesh.nk);
  StructuredBlock& block = grid.blocks.back();
  for (int k = 0; k < mesh.nk; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < mesh.ni; ++i) {
        const Eigen::Vector2d& p = mesh.at(i, k);
        // The section's (x, y) plane is the pitch plane x–z of the body axes
        // (z up, so positive α lifts); the span runs along −y, which keeps
        // the block right-handed.
        block.SetPoint(i, j, k, {p.x(), -j * kSpan, p.y()});
      }
    }
  }
  grid.patches = {{0, BlockFace::kIMin, BoundaryKind::kPeriodic},
                  {0, BlockFace::kIMax, BoundaryKind::kPeriodic},
                  {0, BlockFace::kJMin, BoundaryKind::kSymmetry},
                  {0, BlockFace::kJMax, BoundaryKind::kSymmetry},
                  {0, BlockFace::kKMin, BoundaryKind::kWall},
                  {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  return grid;
}

}  // namespace dynderiv::grid
