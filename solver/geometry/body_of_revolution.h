#ifndef DYNDERIV_SOLVER_GEOMETRY_BODY_OF_REVOLUTION_H_
#define DYNDERIV_SOLVER_GEOMETRY_BODY_OF_REVOLUTION_H_

namespace dynderiv::geometry {

// A point of the meridian curve r(x) of an axisymmetric body, with the unit
// normal pointing out of the body (into the flow).
struct MeridianPoint {
  double x = 0.0;
  double r = 0.0;
  double normal_x = 0.0;
  double normal_r = 0.0;
};

// A body of revolution about the x axis, nose at the smallest x. The meridian
// runs from the nose point on the axis (r = 0) to the base shoulder, and is
// parametrized by arc length s in [0, ArcLength()].
class BodyOfRevolution {
 public:
  virtual ~BodyOfRevolution() = default;

  virtual double ArcLength() const = 0;
  // REQUIRES: 0 <= s <= ArcLength().
  virtual MeridianPoint AtArc(double s) const = 0;

  // x of the nose point and of the base plane.
  virtual double NoseX() const = 0;
  virtual double BaseX() const = 0;
  // Radius at the base plane (the shoulder), > 0.
  virtual double BaseRadius() const = 0;
  // Radius of curvature of a blunt nose; 0 for a pointed one.
  virtual double NoseRadius() const = 0;
  // Largest inclination of the flank to the axis, radians, not counting a
  // spherical nose cap: what sets the strength of the shock it carries.
  virtual double FlankAngle() const = 0;

  // Enclosed volume between the nose and the base plane, and the lateral
  // (wetted) area, base disc excluded. Exact for the analytic shapes.
  virtual double Volume() const = 0;
  virtual double WettedArea() const = 0;

  double Length() const { return BaseX() - NoseX(); }
};

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_BODY_OF_REVOLUTION_H_
