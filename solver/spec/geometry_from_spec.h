#ifndef DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_
#define DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/fin_set.h"
#include "solver/geometry/section_shape.h"

namespace dynderiv::spec {

// The shape a case spec describes: exactly one of `body` and `section`.
// A flat plate (geometry.flat_plate), lengths in geometry units.
struct FlatPlateShape {
  double length = 0.0;
  double upstream_length = 0.0;
  double height = 0.0;
  double leading_edge_spacing = 0.0;
};

// Exactly one of body, section and flat_plate is set (a finned body sets
// body and fins).
struct CaseGeometry {
  std::unique_ptr<geometry::BodyOfRevolution> body;
  std::unique_ptr<geometry::SectionShape> section;
  std::optional<FlatPlateShape> flat_plate;
  // A finned body's fins (beside its `body`).
  std::optional<geometry::FinSet> fins;
  // The spec's oneof key: "sharp_cone", "blunt_cone", "ogive_cylinder",
  // "cone_cylinder", "profile", "finned_body", "section" or "flat_plate".
  std::string family;
  // A finned body's own body's key ("cone_cylinder", …); empty otherwise.
  std::string body_family;
  // Base diameter (bodies; the largest diameter of a profile), chord or
  // plate length.
  double natural_length = 0.0;
};

// INVALID_ARGUMENT naming the spec path ("geometry.blunt_cone.nose_radius
// = 0.6 must be smaller than …") for every bad parameter, and for a missing
// shape.
absl::StatusOr<CaseGeometry> GeometryFromSpec(const v1::Geometry& geometry);

// A flat plate's grid holds its upper side, with a symmetry plane ahead:
// it stands for the whole plate only in steady flow at zero incidence.
// INVALID_ARGUMENT naming motion, flow.alpha_deg / beta_deg and
// grid.outer_distance (not used by plates) otherwise.
// REQUIRES: spec.geometry() is a flat plate; defaults applied.
absl::Status CheckFlatPlateCase(const v1::CaseSpec& spec);

// Sections and flat plates: one cell in y, spanning y = −1 to 0.
bool IsTwoDimensional(const v1::Geometry& geometry);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_GEOMETRY_FROM_SPEC_H_
