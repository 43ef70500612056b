#include "solver/geometry/analytic_bodies.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/geometry/segmented_body.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxHalfAngleDeg = 60.0;

absl::Status RequirePositive(const char* field, double value) {
  if (std::isfinite(value) && value > 0.0) return absl::OkStatus();
  return InvalidField(field, FieldValue(value), "must be a finite number > 0");
}

absl::Status RequireHalfAngle(double half_angle_deg) {
  if (std::isfinite(half_angle_deg) && half_angle_deg > 0.0 &&
      half_angle_deg < kMaxHalfAngleDeg) {
    return absl::OkStatus();
  }
  return InvalidField(
      "half_angle_deg", FieldValue(half_angle_deg),
      absl::StrFormat("must be in (0, %g) degrees", kMaxHalfAngleDeg));
}

// Spherical cap centred on the axis from the front point (φ = π) to the
// tangency with a flank inclined at theta, then the flank line to x_end.
std::vector<MeridianSegment> SphereConeSegments(double x_front,
                                                double nose_radius,
                                                double theta, double x_end,
                                                double r_end) {
  const double xc = x_front + nose_radius;
  const double phi_tangent = kPi / 2.0 + theta;
  const double xt = xc + nose_radius * std::cos(phi_tangent);
  const double rt = nose_radius * std::sin(phi_tangent);
  return {MeridianSegment::Arc(xc, 0.0, nose_radius, kPi, phi_tangent),
          MeridianSegment::Line(xt, rt, x_end, r_end)};
}

}  // namespace

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeSharpCone(
    const SharpConeParams& params) {
  RETURN_IF_ERROR(RequireHalfAngle(params.half_angle_deg));
  RETURN_IF_ERROR(RequirePositive("length", params.length));
  const double theta = params.half_angle_deg * kPi / 180.0;
  return std::make_unique<SegmentedBody>(
      std::vector<MeridianSegment>{MeridianSegment::Line(
          0.0, 0.0, params.length, params.length * std::tan(theta))},
      SegmentedBody::Shape{.nose_radius = 0.0, .flank_angle = theta});
}

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeBluntCone(
    const BluntConeParams& params) {
  RETURN_IF_ERROR(RequireHalfAngle(params.half_angle_deg));
  RETURN_IF_ERROR(RequirePositive("nose_radius", params.nose_radius));
  RETURN_IF_ERROR(RequirePositive("base_radius", params.base_radius));
  if (params.nose_radius >= params.base_radius) {
    return InvalidField("nose_radius", FieldValue(params.nose_radius),
                        absl::StrFormat("must be smaller than base_radius = %g",
                                        params.base_radius));
  }
  const double theta = params.half_angle_deg * kPi / 180.0;
  // Tangency at r = Rn·cos θ < Rb, so the flank always has positive length.
  const double xt = params.nose_radius * (1.0 - std::sin(theta));
  const double rt = params.nose_radius * std::cos(theta);
  const double x_end = xt + (params.base_radius - rt) / std::tan(theta);
  return std::make_unique<SegmentedBody>(
      SphereConeSegments(0.0, params.nose_radius, theta, x_end,
                         params.base_radius),
      SegmentedBody::Shape{.nose_radius = params.nose_radius,
                           .flank_angle = theta});
}

namespace {

// A nose on a cylinder: the diameter and the lengths in calibers.
absl::Status CheckNoseCylinder(double diameter, double nose_calibers,
                               double total_calibers) {
  RETURN_IF_ERROR(RequirePositive("diameter", diameter));
  RETURN_IF_ERROR(RequirePositive("nose_length_calibers", nose_calibers));
  if (!std::isfinite(total_calibers) || total_calibers < nose_calibers) {
    return InvalidField(
        "total_length_calibers", FieldValue(total_calibers),
        absl::StrFormat("must be >= nose_length_calibers = %g (the nose "
                        "cannot be longer than the body)",
                        nose_calibers));
  }
  return absl::OkStatus();
}

// The pointed nose's segment, then the cylinder to total_length (none when
// the nose is the whole body).
std::unique_ptr<BodyOfRevolution> OnCylinder(MeridianSegment nose,
                                             double radius, double nose_length,
                                             double total_length,
                                             double flank_angle) {
  std::vector<MeridianSegment> segments = {nose};
  if (total_length > nose_length) {
    segments.push_back(
        MeridianSegment::Line(nose_length, radius, total_length, radius));
  }
  return std::make_unique<SegmentedBody>(
      std::move(segments),
      SegmentedBody::Shape{.nose_radius = 0.0, .flank_angle = flank_angle});
}

}  // namespace

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeOgiveCylinder(
    const OgiveCylinderParams& params) {
  RETURN_IF_ERROR(CheckNoseCylinder(params.diameter,
                                    params.nose_length_calibers,
                                    params.total_length_calibers));
  const double radius = params.diameter / 2.0;
  const double nose_length = params.nose_length_calibers * params.diameter;
  const double total_length = params.total_length_calibers * params.diameter;
  // Tangent ogive: arc radius ρ = (R² + Ln²)/(2R), centre (Ln, R − ρ).
  const double rho =
      (radius * radius + nose_length * nose_length) / (2.0 * radius);
  const double rc = radius - rho;
  const double phi_tip = std::atan2(-rc, -nose_length);
  return OnCylinder(
      MeridianSegment::Arc(nose_length, rc, rho, phi_tip, kPi / 2.0), radius,
      nose_length, total_length, phi_tip - kPi / 2.0);
}

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeConeCylinder(
    const ConeCylinderParams& params) {
  RETURN_IF_ERROR(CheckNoseCylinder(params.diameter,
                                    params.nose_length_calibers,
                                    params.total_length_calibers));
  const double radius = params.diameter / 2.0;
  const double nose_length = params.nose_length_calibers * params.diameter;
  const double total_length = params.total_length_calibers * params.diameter;
  return OnCylinder(MeridianSegment::Line(0.0, 0.0, nose_length, radius),
                    radius, nose_length, total_length,
                    std::atan2(radius, nose_length));
}

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeSphereConeThrough(
    double x_front, double nose_radius, double x_base, double r_base) {
  RETURN_IF_ERROR(RequirePositive("nose_radius", nose_radius));
  const double xc = x_front + nose_radius;
  const double distance = std::hypot(x_base - xc, r_base);
  if (r_base <= 0.0 || distance <= nose_radius) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the base point (%g, %g) lies inside the nose sphere of radius %g",
        x_base, r_base, nose_radius));
  }
  // Upper tangent from the base point to the nose sphere.
  const double theta =
      std::atan2(r_base, x_base - xc) + std::asin(nose_radius / distance);
  if (theta >= kPi / 2.0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "a flank through (%g, %g) tangent to a sphere of radius %g leans "
        "forward (%g deg)",
        x_base, r_base, nose_radius, theta * 180.0 / kPi));
  }
  return std::make_unique<SegmentedBody>(
      SphereConeSegments(x_front, nose_radius, theta, x_base, r_base),
      SegmentedBody::Shape{.nose_radius = nose_radius, .flank_angle = theta});
}

}  // namespace dynderiv::geometry
