#ifndef DYNDERIV_SOLVER_GEOMETRY_SEGMENTED_BODY_H_
#define DYNDERIV_SOLVER_GEOMETRY_SEGMENTED_BODY_H_

#include <vector>

#include "solver/geometry/body_of_revolution.h"

namespace dynderiv::geometry {

// One piece of a meridian: a straight line (x0, r0) → (x1, r1), or a circular
// arc of centre (xc, rc) and radius rho from polar angle phi0 to phi1
// (point = centre + rho·(cos φ, sin φ)).
struct MeridianSegment {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  double x0 = 0, r0 = 0, x1 = 0, r1 = 0;               // line
  double xc = 0, rc = 0, rho = 0, phi0 = 0, phi1 = 0;  // arc

  static MeridianSegment Line(double x0, double r0, double x1, double r1);
  static MeridianSegment Arc(double xc, double rc, double rho, double phi0,
                             double phi1);

  double ArcLength() const;
  // REQUIRES: 0 <= s <= ArcLength(); s measured from the segment's start.
  MeridianPoint AtArc(double s) const;
  // π∫r² dx (signed by dx) and 2π∫r ds, in closed form.
  double Volume() const;
  double LateralArea() const;
};

// A body whose meridian is a chain of lines and circular arcs: cones,
// sphere-cones, tangent ogives and cylinders, all with exact points, normals,
// arc length, volume and area. The outward normal is the tangent turned +90°
// in the (x, r) plane, so the chain must run from the nose to the base with
// the body on its right.
class SegmentedBody final : public BodyOfRevolution {
 public:
  struct Shape {
    double nose_radius = 0.0;
    double flank_angle = 0.0;
  };
  // REQUIRES: segments non-empty, contiguous, starting on the axis.
  SegmentedBody(std::vector<MeridianSegment> segments, Shape shape);

  double ArcLength() const override { return cumulative_.back(); }
  MeridianPoint AtArc(double s) const override;
  double NoseX() const override;
  double BaseX() const override;
  double BaseRadius() const override;
  double NoseRadius() const override { return shape_.nose_radius; }
  double FlankAngle() const override { return shape_.flank_angle; }
  double Volume() const override;
  double WettedArea() const override;

 private:
  std::vector<MeridianSegment> segments_;
  std::vector<double> cumulative_;  // arc length at each segment's start, +end
  Shape shape_;
};

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_SEGMENTED_BODY_H_
