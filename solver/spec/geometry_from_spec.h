#ifndef DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_
#define DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/section_shape.h"

namespace dynderiv::spec {

// The shape a case spec describes: exactly one of `body` and `section`.
struct CaseGeometry {
  std::unique_ptr<geometry::BodyOfRevolution> body;
  std::unique_ptr<geometry::SectionShape> section;
  // The spec's oneof key: "sharp_cone", "blunt_cone", "ogive_cylinder",
  // "profile" or "section".
  std::string family;
  // Base diameter (bodies; the largest diameter of a profile) or chord.
  double natural_length = 0.0;
};

// INVALID_ARGUMENT naming the spec path ("geometry.blunt_cone.nose_radius
// = 0.6 must be smaller than …") for every bad parameter, and for a missing
// shape.
absl::StatusOr<CaseGeometry> GeometryFromSpec(const v1::Geometry& geometry);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_
