#ifndef DYNDERIV_SOLVER_GEOMETRY_SECTION_SHAPE_H_
#define DYNDERIV_SOLVER_GEOMETRY_SECTION_SHAPE_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace dynderiv::geometry {

// A point of a section contour with the unit normal out of the section.
struct ContourPoint {
  double x = 0.0;
  double y = 0.0;
  double normal_x = 0.0;
  double normal_y = 0.0;
};

// A thin two-dimensional section, leading edge at x = 0, trailing edge at
// x = chord, described by a half-thickness and a camber line (the NACA
// construction: thickness laid off normal to the camber line).
//
// The contour is parametrized counterclockwise by u in [0, 1]: u = 0 the
// trailing edge, the upper surface to the leading edge at u = 1/2, the lower
// surface back to the trailing edge at u = 1, with x/c = (1 + cos 2πu)/2 —
// cosine clustering at both edges comes with the parametrization.
class SectionShape {
 public:
  virtual ~SectionShape() = default;

  double Chord() const { return chord_; }
  // At a sharp edge the normal is the bisector of the two sides.
  ContourPoint AtParameter(double u) const;
  // Enclosed area: exact for the diamond and the biconvex section, Gauss
  // quadrature of the thickness for the NACA sections.
  virtual double Area() const;
  // True when the leading edge is rounded (the thickness slope is infinite
  // there and the normal is the camber line's backward direction); the
  // trailing edge is always sharp.
  virtual bool RoundLeadingEdge() const { return false; }

 protected:
  explicit SectionShape(double chord) : chord_(chord) {}

  // In chord units, xi = x/c in [0, 1].
  virtual double HalfThickness(double xi) const = 0;
  virtual double HalfThicknessSlope(double xi) const = 0;
  virtual double Camber(double /*xi*/) const { return 0.0; }
  virtual double CamberSlope(double /*xi*/) const { return 0.0; }
  virtual double CamberCurvature(double /*xi*/) const { return 0.0; }

 private:
  // Surface point and tangent dP/dξ (unnormalized) at xi on one side.
  void Surface(double xi, double side, double* x, double* y, double* tx,
               double* ty) const;

  double chord_;
};

struct SectionParams {
  enum class Shape { kDiamond, kBiconvex, kNaca4Digit };
  Shape shape = Shape::kDiamond;
  double thickness_ratio = 0.0;  // (0, 0.3]; diamond and biconvex
  std::string naca_digits;       // "MPTT"; NACA 4-digit only
  double chord = 0.0;            // > 0
};

// Validates the parameters (messages name "thickness_ratio", "naca_digits",
// "chord") and builds the section.
absl::StatusOr<std::unique_ptr<SectionShape>> MakeSection(
    const SectionParams& params);

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_SECTION_SHAPE_H_
