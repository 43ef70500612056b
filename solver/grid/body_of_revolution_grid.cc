#include "solver/grid/body_of_revolution_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/grid/elliptic_smoothing.h"
#include "solver/grid/outer_boundary.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoseClustering = 0.5;
constexpr double kBlendFraction = 0.1;

double StationFraction(double xi) {
  return xi - kNoseClustering * std::sin(kPi * xi) / kPi;
}

double SmoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Eigen::Vector2d Blend(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      double w) {
  return ((1.0 - w) * a + w * b).normalized();
}

}  // namespace

absl::StatusOr<Mesh2d> BuildMeridianMesh(const geometry::BodyOfRevolution& body,
                                         const BodyGridOptions& options) {
  if (!(options.mach > 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "flow.mach = %g: a body-of-revolution grid is a forebody grid that "
        "ends at the base plane with a supersonic outflow, so it needs "
        "flow.mach > 1; a subsonic freestream needs a wake grid, which "
        "dynderiv does not generate (load one with grid.plot3d_file)",
        options.mach));
  }
  const WallClustering clustering{options.normal, options.wall_spacing,
                                  options.growth_limit};
  OuterBoundaryRequest request;
  request.mach = options.mach;
  request.gamma = options.gamma;
  request.reference_length = options.reference_length;
  request.base_gap = options.outer_gap;
  request.min_front_gap = 2.0 * options.normal * options.wall_spacing;
  ASSIGN_OR_RETURN(auto outer, MakeOuterBoundary(body, request));

  const double body_arc = body.ArcLength(), outer_arc = outer->ArcLength();
  const bool pointed = body.NoseRadius() == 0.0;
  const Eigen::Vector2d forward(-1.0, 0.0), radial(0.0, 1.0);
  std::vector<GridLine> lines(static_cast<size_t>(options.axial) + 1);
  for (int i = 0; i <= options.axial; ++i) {
    const double xi = static_cast<double>(i) / options.axial;
    const double f = i == options.axial ? 1.0 : StationFraction(xi);
    const geometry::MeridianPoint w = body.AtArc(body_arc * f);
    const geometry::MeridianPoint o = outer->AtArc(outer_arc * f);
    GridLine& line = lines[i];
    line.wall = {w.x, w.r};
    line.outer = {o.x, o.r};
    line.direction = {w.normal_x, w.normal_r};
    if (pointed) {
      line.direction =
          Blend(forward, line.direction, SmoothStep(xi / kBlendFraction));
    }
    line.direction =
        Blend(line.direction, radial,
              SmoothStep((xi - 1.0 + kBlendFraction) / kBlendFraction));
  }
  lines.front().wall.y() = 0.0;
  lines.front().outer.y() = 0.0;
  lines.front().direction = forward;
  lines.back().direction = radial;
  lines.back().outer.x() = lines.back().wall.x();

  ASSIGN_OR_RETURN(auto mesh, BuildNormalLineMesh(lines, clustering));
  if (options.smoothing_iterations > 0) {
    RETURN_IF_ERROR(SmoothMesh(options.smoothing_iterations, clustering,
                               /*periodic_i=*/false, &mesh));
  }
  // The axis line and the base plane exactly, whatever the curve round-off.
  for (int k = 0; k < mesh.nk; ++k) {
    mesh.at(0, k).y() = 0.0;
    mesh.at(mesh.ni - 1, k).x() = lines.back().wall.x();
  }
  return mesh;
}

absl::StatusOr<StructuredGrid> GenerateBodyOfRevolutionGrid(
    const geometry::BodyOfRevolution& body, const BodyGridOptions& options) {
  // The options carry no defaults (spec:: fills them): catch one left out.
  if (options.axial < 2 || options.circumferential < 2 || options.normal < 2 ||
      !(options.wall_spacing > 0.0) || !(options.growth_limit > 1.0) ||
      !(options.gamma > 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "body grid options: axial %d, circumferential %d, normal %d (each "
        ">= 2), wall_spacing %g (> 0), growth_limit %g (> 1), gamma %g (> 1)",
        options.axial, options.circumferential, options.normal,
        options.wall_spacing, options.growth_limit, options.gamma));
  }
  ASSIGN_OR_RETURN(auto meridian, BuildMeridianMesh(body, options));
  const int nc = options.circumferential;
  const double sweep = options.half_body ? kPi : 2.0 * kPi;
  // Mirror-exact angles: the node at sweep − φ is the exact mirror image of
  // the node at φ (half body: z → −z; full body: y → −y), and the seam and
  // symmetry-plane nodes have exactly y = 0.
  std::vector<double> sin_phi(nc + 1), cos_phi(nc + 1);
  for (int j = 0; 2 * j <= nc; ++j) {
    const double phi = sweep * j / nc;
    sin_phi[j] = std::sin(phi);
    cos_phi[j] = std::cos(phi);
    sin_phi[nc - j] = options.half_body ? sin_phi[j] : -sin_phi[j];
    cos_phi[nc - j] = options.half_body ? -cos_phi[j] : cos_phi[j];
  }
  if (nc % 2 == 0) {
    (options.half_body ? cos_phi : sin_phi)[nc / 2] = 0.0;
  }
  sin_phi[0] = sin_phi[nc] = 0.0;
  cos_phi[0] = 1.0;
  cos_phi[nc] = options.half_body ? -1.0 : 1.0;

  StructuredGrid grid;
  grid.blocks.emplace_back(meridian.ni, nc + 1, meridian.nk);
  StructuredBlock& block = grid.blocks.back();
  for (int k = 0; k < meridian.nk; ++k) {
    for (int j = 0; j <= nc; ++j) {
      for (int i = 0; i < meridian.ni; ++i) {
        const Eigen::Vector2d& p = meridian.at(i, k);
        block.SetPoint(i, j, k,
                       {p.x(), p.y() * sin_phi[j], p.y() * cos_phi[j]});
      }
    }
  }
  const BoundaryKind circumferential =
      options.half_body ? BoundaryKind::kSymmetry : BoundaryKind::kPeriodic;
  grid.patches = {{0, BlockFace::kIMin, BoundaryKind::kAxis},
                  {0, BlockFace::kIMax, BoundaryKind::kSupersonicOutflow},
                  {0, BlockFace::kJMin, circumferential},
                  {0, BlockFace::kJMax, circumferential},
                  {0, BlockFace::kKMin, BoundaryKind::kWall},
                  {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  return grid;
}

}  // namespace dynderiv::grid
