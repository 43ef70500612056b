#include "solver/geometry/profile_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/numerics/gauss_legendre.h"
#include "solver/status/field_violation.h"

namespace dynderiv::geometry {
namespace {

// Gauss pieces per knot interval for the non-polynomial integrands.
constexpr int kPieces = 8;

std::vector<double> ChordLengths(const std::vector<ProfilePoint>& points) {
  std::vector<double> u = {0.0};
  for (size_t i = 1; i < points.size(); ++i) {
    u.push_back(u.back() + std::hypot(points[i].x - points[i - 1].x,
                                      points[i].r - points[i - 1].r));
  }
  return u;
}

std::vector<double> Column(const std::vector<ProfilePoint>& points,
                           double ProfilePoint::*member) {
  std::vector<double> values;
  for (const ProfilePoint& p : points) values.push_back(p.*member);
  return values;
}

}  // namespace

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> ProfileBody::Create(
    const std::vector<ProfilePoint>& points) {
  if (points.size() < 3) {
    return InvalidField("points", absl::StrFormat("%d entries", points.size()),
                        "at least 3 are needed");
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].r)) {
      return InvalidField(absl::StrFormat("points[%d]", i),
                          absl::StrFormat("(%g, %g)", points[i].x, points[i].r),
                          "must be finite");
    }
    if (i > 0 && points[i].x <= points[i - 1].x) {
      return InvalidField(
          absl::StrFormat("points[%d].x", i), FieldValue(points[i].x),
          absl::StrFormat("must be greater than points[%d].x = %g (x "
                          "strictly increasing from the nose)",
                          i - 1, points[i - 1].x));
    }
    if (i == 0 && points[i].r != 0.0) {
      return InvalidField("points[0].r", FieldValue(points[i].r),
                          "must be 0: the profile starts on the axis");
    }
    if (i > 0 && !(points[i].r > 0.0)) {
      return InvalidField(absl::StrFormat("points[%d].r", i),
                          FieldValue(points[i].r),
                          "must be > 0 (only the nose point is on the axis)");
    }
  }
  return std::unique_ptr<BodyOfRevolution>(new ProfileBody(points));
}

ProfileBody::ProfileBody(const std::vector<ProfilePoint>& points)
    : points_(points),
      knots_(ChordLengths(points)),
      x_of_u_(knots_, Column(points, &ProfilePoint::x)),
      r_of_u_(knots_, Column(points, &ProfilePoint::r)),
      arc_([this](double u) { return Speed(u); }, knots_, kPieces) {
  // A first chord steeper than 45° is a blunt nose: its radius from the
  // circle tangent to the nose normal through the second point.
  const double dx = points[1].x - points[0].x, dr = points[1].r;
  const bool blunt = dr > dx;
  if (blunt) nose_radius_ = (dx * dx + dr * dr) / (2.0 * dx);
  for (size_t i = blunt ? 1 : 0; i + 1 < points.size(); ++i) {
    flank_angle_ =
        std::max(flank_angle_, std::atan2(points[i + 1].r - points[i].r,
                                          points[i + 1].x - points[i].x));
  }
}

double ProfileBody::Speed(double u) const {
  return std::hypot(x_of_u_.Derivative(u), r_of_u_.Derivative(u));
}

MeridianPoint ProfileBody::AtArc(double s) const {
  // ParameterAt clamps s to the ends, where the spline returns the end
  // points exactly (r = 0 at the nose).
  const double u = arc_.ParameterAt(s);
  MeridianPoint p;
  p.x = x_of_u_(u);
  p.r = r_of_u_(u);
  const double tx = x_of_u_.Derivative(u), tr = r_of_u_.Derivative(u);
  const double speed = std::hypot(tx, tr);
  p.normal_x = -tr / speed;
  p.normal_r = tx / speed;
  return p;
}

double ProfileBody::Volume() const {
  double volume = 0.0;
  for (size_t i = 0; i + 1 < knots_.size(); ++i) {
    volume += numerics::GaussLegendre5(knots_[i], knots_[i + 1], [&](double u) {
      const double r = r_of_u_(u);
      return r * r * x_of_u_.Derivative(u);
    });
  }
  return std::numbers::pi * volume;
}

double ProfileBody::WettedArea() const {
  double area = 0.0;
  for (size_t i = 0; i + 1 < knots_.size(); ++i) {
    area += numerics::CompositeGaussLegendre5(
        knots_[i], knots_[i + 1], kPieces,
        [&](double u) { return r_of_u_(u) * Speed(u); });
  }
  return 2.0 * std::numbers::pi * area;
}

}  // namespace dynderiv::geometry
