#ifndef DYNDERIV_SOLVER_GEOMETRY_PROFILE_BODY_H_
#define DYNDERIV_SOLVER_GEOMETRY_PROFILE_BODY_H_

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/geometry/body_of_revolution.h"
#include "solver/numerics/arc_length.h"
#include "solver/numerics/cubic_spline.h"

namespace dynderiv::geometry {

struct ProfilePoint {
  double x = 0.0;
  double r = 0.0;
};

// A body of revolution through user (x, r) points: a parametric natural cubic
// spline in the chord-length parameter, so a blunt nose (dr/dx infinite) is
// as smooth as a pointed one. Arc length and wetted area by Gauss–Legendre
// quadrature; the volume quadrature is exact for the cubic pieces.
class ProfileBody final : public BodyOfRevolution {
 public:
  // Validates: at least 3 finite points, x strictly increasing, r = 0 at the
  // first point and r > 0 elsewhere. Messages name "points[i].x" etc.
  static absl::StatusOr<std::unique_ptr<BodyOfRevolution>> Create(
      const std::vector<ProfilePoint>& points);

  // The arc-length table calls back into this object.
  ProfileBody(const ProfileBody&) = delete;
  ProfileBody& operator=(const ProfileBody&) = delete;

  double ArcLength() const override { return arc_.Total(); }
  MeridianPoint AtArc(double s) const override;
  double NoseX() const override { return points_.front().x; }
  double BaseX() const override { return points_.back().x; }
  double BaseRadius() const override { return points_.back().r; }
  double NoseRadius() const override { return nose_radius_; }
  double FlankAngle() const override { return flank_angle_; }
  double Volume() const override;
  double WettedArea() const override;

 private:
  explicit ProfileBody(const std::vector<ProfilePoint>& points);
  double Speed(double u) const;

  std::vector<ProfilePoint> points_;
  std::vector<double> knots_;  // chord-length parameter
  numerics::CubicSpline x_of_u_;
  numerics::CubicSpline r_of_u_;
  numerics::ArcLengthTable arc_;
  double nose_radius_ = 0.0;
  double flank_angle_ = 0.0;
};

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_PROFILE_BODY_H_
