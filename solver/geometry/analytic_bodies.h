#ifndef DYNDERIV_SOLVER_GEOMETRY_ANALYTIC_BODIES_H_
#define DYNDERIV_SOLVER_GEOMETRY_ANALYTIC_BODIES_H_

#include <memory>

#include "absl/status/statusor.h"
#include "solver/geometry/body_of_revolution.h"

// Factories for the bodies of revolution with closed-form meridians. Each
// validates its parameters; an error message names the parameter as the case
// spec spells it (the caller adds the path, e.g. "geometry.blunt_cone.").
namespace dynderiv::geometry {

// Nose at x = 0 in every case.
struct SharpConeParams {
  double half_angle_deg = 0.0;  // (0, 60)
  double length = 0.0;          // > 0
};

struct BluntConeParams {
  double half_angle_deg = 0.0;  // (0, 60)
  double nose_radius = 0.0;     // (0, base_radius)
  double base_radius = 0.0;     // > 0
};

// Tangent ogive (circular-arc meridian tangent to the cylinder) on a cylinder.
struct OgiveCylinderParams {
  double diameter = 0.0;               // > 0
  double nose_length_calibers = 0.0;   // > 0
  double total_length_calibers = 0.0;  // >= nose_length_calibers
};

// A pointed conical nose on a cylinder, with a corner where they meet
// (the Army-Navy Basic Finner's body: a 10° cone 2.84 calibers long).
struct ConeCylinderParams {
  double diameter = 0.0;               // > 0
  double nose_length_calibers = 0.0;   // > 0
  double total_length_calibers = 0.0;  // >= nose_length_calibers
};

absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeSharpCone(
    const SharpConeParams& params);
absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeBluntCone(
    const BluntConeParams& params);
absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeOgiveCylinder(
    const OgiveCylinderParams& params);
absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeConeCylinder(
    const ConeCylinderParams& params);

// The sphere-cone through the axis point (x_front, 0) with a spherical cap of
// `nose_radius` whose tangent flank ends exactly at (x_base, r_base): the
// shape of the generated grids' outer boundary. Fails when the cap does not
// fit or the flank would lean forward.
absl::StatusOr<std::unique_ptr<BodyOfRevolution>> MakeSphereConeThrough(
    double x_front, double nose_radius, double x_base, double r_base);

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_ANALYTIC_BODIES_H_
