#include "solver/spec/geometry_from_spec.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "solver/geometry/analytic_bodies.h"
#include "solver/geometry/profile_body.h"
#include "solver/spec/enum_names.h"
#include "solver/spec/field_checks.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::spec {
namespace {

// The factories name the parameter; the spec path goes in front.
template <typename T>
absl::StatusOr<T> WithPath(absl::StatusOr<T> result, absl::string_view path) {
  if (result.ok()) return result;
  return PrefixFieldPaths(result.status(), path);
}

absl::StatusOr<CaseGeometry> FromBody(
    absl::StatusOr<std::unique_ptr<geometry::BodyOfRevolution>> body,
    absl::string_view family, double natural_length) {
  ASSIGN_OR_RETURN(
      auto named, WithPath(std::move(body), absl::StrCat("geometry.", family)));
  CaseGeometry g;
  g.body = std::move(named);
  g.family = std::string(family);
  g.natural_length = natural_length;
  return g;
}

}  // namespace

absl::StatusOr<CaseGeometry> GeometryFromSpec(const v1::Geometry& geometry) {
  switch (geometry.shape_case()) {
    case v1::Geometry::kSharpCone: {
      const auto& c = geometry.sharp_cone();
      auto body = geometry::MakeSharpCone(
          {.half_angle_deg = c.half_angle_deg(), .length = c.length()});
      const double d = body.ok() ? 2.0 * (*body)->BaseRadius() : 0.0;
      return FromBody(std::move(body), "sharp_cone", d);
    }
    case v1::Geometry::kBluntCone: {
      const auto& c = geometry.blunt_cone();
      return FromBody(
          geometry::MakeBluntCone({.half_angle_deg = c.half_angle_deg(),
                                   .nose_radius = c.nose_radius(),
                                   .base_radius = c.base_radius()}),
          "blunt_cone", 2.0 * c.base_radius());
    }
    case v1::Geometry::kOgiveCylinder: {
      const auto& c = geometry.ogive_cylinder();
      return FromBody(geometry::MakeOgiveCylinder(
                          {.diameter = c.diameter(),
                           .nose_length_calibers = c.nose_length_calibers(),
                           .total_length_calibers = c.total_length_calibers()}),
                      "ogive_cylinder", c.diameter());
    }
    case v1::Geometry::kProfile: {
      std::vector<geometry::ProfilePoint> points;
      double r_max = 0.0;
      for (const auto& p : geometry.profile().points()) {
        points.push_back({p.x(), p.r()});
        r_max = std::max(r_max, p.r());
      }
      return FromBody(geometry::ProfileBody::Create(points), "profile",
                      2.0 * r_max);
    }
    case v1::Geometry::kSection: {
      const auto& s = geometry.section();
      geometry::SectionParams params;
      switch (s.shape()) {
        case v1::Section::DIAMOND:
          params.shape = geometry::SectionParams::Shape::kDiamond;
          break;
        case v1::Section::BICONVEX:
          params.shape = geometry::SectionParams::Shape::kBiconvex;
          break;
        case v1::Section::NACA_4DIGIT:
          params.shape = geometry::SectionParams::Shape::kNaca4Digit;
          break;
        default:
          return InvalidField(
              "geometry.section.shape", v1::Section::Shape_Name(s.shape()),
              absl::StrCat("one of ",
                           EnumValueList(v1::Section::Shape_descriptor())));
      }
      params.thickness_ratio = s.thickness_ratio();
      params.naca_digits = s.naca_digits();
      params.chord = s.chord();
      auto section =
          WithPath(geometry::MakeSection(params), "geometry.section");
      if (!section.ok()) return section.status();
      CaseGeometry g;
      g.section = std::move(*section);
      g.family = "section";
      g.natural_length = s.chord();
      return g;
    }
    case v1::Geometry::kFlatPlate: {
      const auto& p = geometry.flat_plate();
      FieldViolationList violations;
      CheckRange(violations, "geometry.flat_plate.length", p.length(),
                 Open(0, INFINITY));
      CheckRange(violations, "geometry.flat_plate.upstream_length",
                 p.upstream_length(), Closed(0.05, 10));
      CheckRange(violations, "geometry.flat_plate.height", p.height(),
                 Closed(0.05, 100));
      CheckRange(violations, "geometry.flat_plate.leading_edge_spacing",
                 p.leading_edge_spacing(), OpenClosed(0, 0.1));
      if (!violations.empty()) return violations.ToStatus();
      CaseGeometry g;
      g.flat_plate = FlatPlateShape{
          .length = p.length(),
          .upstream_length = p.upstream_length() * p.length(),
          .height = p.height() * p.length(),
          .leading_edge_spacing = p.leading_edge_spacing() * p.length()};
      g.family = "flat_plate";
      g.natural_length = p.length();
      return g;
    }
    case v1::Geometry::SHAPE_NOT_SET:
      break;
  }
  return InvalidField("geometry", "(no shape)",
                      "give one of sharp_cone, blunt_cone, ogive_cylinder, "
                      "profile, section or flat_plate (or grid.plot3d_file or "
                      "grid.cgns_file)");
}

absl::Status CheckFlatPlateCase(const v1::CaseSpec& spec) {
  FieldViolationList violations;
  const auto kind = spec.motion().kind_case();
  if (kind != v1::MotionSpec::kSteady && kind != v1::MotionSpec::KIND_NOT_SET) {
    violations.Add(
        "motion",
        spec.motion().GetDescriptor()->FindFieldByNumber(kind)->name(),
        "a flat plate runs steady only (its grid holds the upper "
        "side: a moving plate would need the lower one)");
  }
  const char* zero_incidence =
      "must be 0 for a flat plate (its grid holds the upper side, with a "
      "symmetry plane ahead of the leading edge)";
  // In a moving case the motion's violation says it, and the run plan's
  // own alpha_deg message stands.
  const bool steady =
      kind == v1::MotionSpec::kSteady || kind == v1::MotionSpec::KIND_NOT_SET;
  if (steady && spec.flow().alpha_deg() != 0.0) {
    violations.Add("flow.alpha_deg", FieldValue(spec.flow().alpha_deg()),
                   zero_incidence);
  }
  if (spec.flow().beta_deg() != 0.0) {
    violations.Add("flow.beta_deg", FieldValue(spec.flow().beta_deg()),
                   zero_incidence);
  }
  if (spec.grid().outer_distance() != 0.0) {
    violations.Add("grid.outer_distance",
                   FieldValue(spec.grid().outer_distance()),
                   "is not used by a flat plate (geometry.flat_plate.height "
                   "sets the domain); leave it out");
  }
  return violations.empty() ? absl::OkStatus() : violations.ToStatus();
}

bool IsTwoDimensional(const v1::Geometry& geometry) {
  return geometry.has_section() || geometry.has_flat_plate();
}

}  // namespace dynderiv::spec
