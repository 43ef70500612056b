#include "solver/grid/body_of_revolution_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/grid/elliptic_smoothing.h"
#include "solver/grid/outer_boundary.h"
#include "solver/grid/wake_block.h"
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

// The stations' arc fractions: StationFraction, remapped piecewise
// linearly so that the station nearest each required fraction lands on it
// (the remap moves a station by less than half a spacing, so the spacings
// stay smooth to within that).
absl::StatusOr<std::vector<double>> Stations(int axial,
                                             std::vector<double> required) {
  std::vector<double> f(axial + 1);
  for (int i = 0; i <= axial; ++i) {
    f[i] = i == axial ? 1.0 : StationFraction(double(i) / axial);
  }
  std::sort(required.begin(), required.end());
  std::vector<int> knot_i{0};
  std::vector<double> knot_f{0.0};
  for (double r : required) {
    int best = 1;
    for (int i = 1; i <= axial; ++i) {
      if (std::abs(f[i] - r) < std::abs(f[best] - r)) best = i;
    }
    if (r >= 1.0) best = axial;
    if (best <= knot_i.back()) {
      if (std::abs(r - knot_f.back()) < 1e-12) continue;
      return absl::InvalidArgumentError(absl::StrFormat(
          "grid.axial = %d cells cannot put a station at each fin edge: "
          "two of them fall on one station; use more axial cells",
          axial));
    }
    knot_i.push_back(best);
    knot_f.push_back(r);
  }
  if (knot_i.back() != axial) {
    knot_i.push_back(axial);
    knot_f.push_back(1.0);
  }
  std::vector<double> out(axial + 1);
  for (size_t m = 0; m + 1 < knot_i.size(); ++m) {
    const int a = knot_i[m], b = knot_i[m + 1];
    const double scale = (knot_f[m + 1] - knot_f[m]) / (f[b] - f[a]);
    for (int i = a; i <= b; ++i) out[i] = knot_f[m] + (f[i] - f[a]) * scale;
  }
  return out;
}

}  // namespace

double ArcAtX(const geometry::BodyOfRevolution& curve, double x) {
  double lo = 0.0, hi = curve.ArcLength();
  if (curve.AtArc(hi).x <= x) return hi;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * curve.ArcLength(); ++it) {
    const double mid = 0.5 * (lo + hi);
    (curve.AtArc(mid).x < x ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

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
  std::vector<double> required;
  for (double x : options.stations_at_x) {
    required.push_back(ArcAtX(body, x) / body_arc);
  }
  ASSIGN_OR_RETURN(const std::vector<double> stations,
                   Stations(options.axial, required));
  std::vector<GridLine> lines(static_cast<size_t>(options.axial) + 1);
  std::vector<bool> straight(lines.size(), false);
  std::vector<double> weight(lines.size(), 0.0);
  for (int i = 0; i <= options.axial; ++i) {
    const double xi = static_cast<double>(i) / options.axial;
    const double f = stations[i];
    const geometry::MeridianPoint w = body.AtArc(body_arc * f);
    // Radial lines: the outer end moves from the matching arc fraction to
    // the wall's own x as the line turns radial.
    const double radial_weight =
        options.radial_blend > 0.0
            ? SmoothStep((w.x - options.radial_from_x + options.radial_blend) /
                         options.radial_blend)
            : (w.x >= options.radial_from_x ? 1.0 : 0.0);
    const double outer_at =
        (1.0 - radial_weight) * outer_arc * f +
        radial_weight * (radial_weight > 0.0 ? ArcAtX(*outer, w.x) : 0.0);
    const geometry::MeridianPoint o = outer->AtArc(outer_at);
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
    if (radial_weight > 0.0) {
      line.direction = Blend(line.direction, radial, radial_weight);
    }
    weight[i] = radial_weight;
    if (radial_weight == 1.0) {
      straight[i] = true;
      line.direction = radial;
      line.outer.x() = line.wall.x();
    }
  }
  lines.front().wall.y() = 0.0;
  lines.front().outer.y() = 0.0;
  lines.front().direction = forward;
  lines.back().direction = radial;
  lines.back().outer.x() = lines.back().wall.x();

  // The pinned node fades in with the radial lines.
  std::optional<PinnedNode> pinned = options.pinned;
  if (pinned.has_value()) pinned->weight = weight;
  ASSIGN_OR_RETURN(auto mesh, BuildNormalLineMesh(lines, clustering, pinned));
  // The radial lines exactly radial, whatever the curve's round-off: a
  // fin's edges lie on them.
  for (int i = 0; i < mesh.ni; ++i) {
    if (!straight[i]) continue;
    for (int k = 0; k < mesh.nk; ++k) mesh.at(i, k).x() = lines[i].wall.x();
  }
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

absl::Status CheckBodyGridOptions(const BodyGridOptions& options) {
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
  return absl::OkStatus();
}

absl::StatusOr<StructuredGrid> GenerateBodyOfRevolutionGrid(
    const geometry::BodyOfRevolution& body, const BodyGridOptions& options) {
  RETURN_IF_ERROR(CheckBodyGridOptions(options));
  ASSIGN_OR_RETURN(auto meridian, BuildMeridianMesh(body, options));
  StructuredGrid grid = RevolveMeridianMesh(meridian, options);
  if (options.wake_length > 0.0) {
    RETURN_IF_ERROR(AddWakeBlock(meridian, options, grid));
  }
  return grid;
}

StructuredGrid RevolveMeridianMesh(const Mesh2d& meridian,
                                   const BodyGridOptions& options) {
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
