#include "solver/grid/outer_boundary.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/geometry/analytic_bodies.h"

namespace dynderiv::grid {
namespace {

constexpr double kRadialMargin = 1.2;
constexpr double kMaxShockAngle = 80.0 * std::numbers::pi / 180.0;
// Billig's vertex radius grows without bound as M → 1; a bigger one changes
// nothing but the size of the grid.
constexpr double kMaxVertexRadiusOverNose = 20.0;
constexpr int kEnclosureSamples = 200;

bool EnclosesShock(const geometry::BodyOfRevolution& outer,
                   const ShockEstimate& shock) {
  for (int m = 1; m <= kEnclosureSamples; ++m) {
    const geometry::MeridianPoint p =
        outer.AtArc(outer.ArcLength() * m / kEnclosureSamples);
    if (p.r < kRadialMargin * shock.RadiusAt(p.x)) return false;
  }
  return true;
}

}  // namespace

double ShockEstimate::RadiusAt(double x) const {
  const double d = x - x_vertex;
  if (d <= 0.0) return 0.0;
  const double t = std::tan(angle);
  if (vertex_radius == 0.0) return d * t;
  // x − x_v = Rc·cot²σ·(√(1 + r²·tan²σ/Rc²) − 1), solved for r.
  const double a = vertex_radius / (t * t);
  const double u = d / a + 1.0;
  return vertex_radius / t * std::sqrt(u * u - 1.0);
}

ShockEstimate EstimateShock(const geometry::BodyOfRevolution& body, double mach,
                            double gamma) {
  ShockEstimate shock;
  const double sd = std::sin(body.FlankAngle());
  const double s2 =
      std::min(0.5 * (gamma + 1.0) * sd * sd + 1.0 / (mach * mach),
               std::pow(std::sin(kMaxShockAngle), 2));
  shock.angle = std::asin(std::sqrt(s2));
  shock.x_vertex = body.NoseX();
  const double rn = body.NoseRadius();
  if (rn > 0.0) {
    shock.x_vertex -= 0.143 * rn * std::exp(3.24 / (mach * mach));
    shock.vertex_radius =
        std::min(1.143 * rn * std::exp(0.54 / std::pow(mach - 1.0, 1.2)),
                 kMaxVertexRadiusOverNose * rn);
  }
  return shock;
}

absl::StatusOr<std::unique_ptr<geometry::BodyOfRevolution>> MakeOuterBoundary(
    const geometry::BodyOfRevolution& body, const OuterBoundaryRequest& req) {
  const ShockEstimate shock = EstimateShock(body, req.mach, req.gamma);
  const double standoff = body.NoseX() - shock.x_vertex;
  const double front_gap = std::max(
      {2.0 * standoff, 0.25 * req.reference_length, req.min_front_gap});
  const double x_front = body.NoseX() - front_gap;
  const double nose_radius = std::max(2.0 * shock.vertex_radius, front_gap);
  const double x_base = body.BaseX();
  const double shoulder = body.BaseRadius();
  auto make = [&](double r_base) {
    return geometry::MakeSphereConeThrough(x_front, nose_radius, x_base,
                                           r_base);
  };

  // The smallest boundary that encloses the shock, growing by 5 % steps.
  double r_base = std::max(kRadialMargin * shock.RadiusAt(x_base),
                           shoulder + 0.5 * req.reference_length);
  absl::StatusOr<std::unique_ptr<geometry::BodyOfRevolution>> outer =
      absl::InternalError("no outer boundary tried");
  bool encloses = false;
  for (int attempt = 0; attempt < 200 && !encloses; ++attempt) {
    if (attempt > 0) r_base *= 1.05;
    outer = make(r_base);
    encloses = outer.ok() && EnclosesShock(**outer, shock);
  }
  if (!encloses) {
    return absl::InternalError(absl::StrFormat(
        "no sphere-cone outer boundary encloses the estimated shock (angle "
        "%g deg)",
        shock.angle * 180.0 / std::numbers::pi));
  }
  if (req.base_gap == 0.0) return outer;

  const double needed = (r_base - shoulder) / req.reference_length;
  auto given = make(shoulder + req.base_gap);
  if (!given.ok() || !EnclosesShock(**given, shock)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "grid.outer_distance = %g reference lengths puts the outer boundary "
        "inside the estimated shock (%.1f deg at Mach %g, with a 20 %% "
        "margin); "
        "it needs >= %.3g, or 0 to choose automatically",
        req.base_gap / req.reference_length,
        shock.angle * 180 / std::numbers::pi, req.mach, needed));
  }
  return given;
}

}  // namespace dynderiv::grid
