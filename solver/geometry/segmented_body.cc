#include "solver/geometry/segmented_body.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace dynderiv::geometry {

MeridianSegment MeridianSegment::Line(double x0, double r0, double x1,
                                      double r1) {
  MeridianSegment s;
  s.kind = Kind::kLine;
  s.x0 = x0;
  s.r0 = r0;
  s.x1 = x1;
  s.r1 = r1;
  return s;
}

MeridianSegment MeridianSegment::Arc(double xc, double rc, double rho,
                                     double phi0, double phi1) {
  MeridianSegment s;
  s.kind = Kind::kArc;
  s.xc = xc;
  s.rc = rc;
  s.rho = rho;
  s.phi0 = phi0;
  s.phi1 = phi1;
  return s;
}

double MeridianSegment::ArcLength() const {
  if (kind == Kind::kLine) return std::hypot(x1 - x0, r1 - r0);
  return rho * std::abs(phi1 - phi0);
}

MeridianPoint MeridianSegment::AtArc(double s) const {
  MeridianPoint p;
  double tx, tr;
  if (kind == Kind::kLine) {
    const double length = ArcLength();
    tx = (x1 - x0) / length;
    tr = (r1 - r0) / length;
    // The end point is returned exactly, so chained segments meet without a
    // round-off gap and the base plane is exactly planar.
    if (s >= length) {
      p.x = x1;
      p.r = r1;
    } else {
      p.x = x0 + s * tx;
      p.r = r0 + s * tr;
    }
  } else {
    const double direction = phi1 >= phi0 ? 1.0 : -1.0;
    const double phi = s >= ArcLength() ? phi1 : phi0 + direction * s / rho;
    p.x = xc + rho * std::cos(phi);
    p.r = rc + rho * std::sin(phi);
    tx = -direction * std::sin(phi);
    tr = direction * std::cos(phi);
  }
  p.normal_x = -tr;
  p.normal_r = tx;
  return p;
}

double MeridianSegment::Volume() const {
  if (kind == Kind::kLine) {
    return std::numbers::pi * (x1 - x0) * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
  }
  // x = xc + ρ cos φ, dx = −ρ sin φ dφ: V = −πρ ∫ (rc + ρ sin φ)² sin φ dφ.
  auto antiderivative = [&](double phi) {
    const double c = std::cos(phi);
    return -rc * rc * c + rc * rho * (phi - std::sin(2.0 * phi) / 2.0) +
           rho * rho * (-c + c * c * c / 3.0);
  };
  return -std::numbers::pi * rho *
         (antiderivative(phi1) - antiderivative(phi0));
}

double MeridianSegment::LateralArea() const {
  if (kind == Kind::kLine) {
    return std::numbers::pi * (r0 + r1) * ArcLength();
  }
  return 2.0 * std::numbers::pi * rho *
         std::abs(rc * (phi1 - phi0) - rho * (std::cos(phi1) - std::cos(phi0)));
}

SegmentedBody::SegmentedBody(std::vector<MeridianSegment> segments, Shape shape)
    : segments_(std::move(segments)), shape_(shape) {
  assert(!segments_.empty());
  cumulative_.push_back(0.0);
  for (const MeridianSegment& segment : segments_) {
    cumulative_.push_back(cumulative_.back() + segment.ArcLength());
  }
}

MeridianPoint SegmentedBody::AtArc(double s) const {
  const auto it =
      std::upper_bound(cumulative_.begin() + 1, cumulative_.end() - 1, s);
  const size_t index = static_cast<size_t>(it - cumulative_.begin()) - 1;
  return segments_[index].AtArc(s - cumulative_[index]);
}

double SegmentedBody::NoseX() const { return AtArc(0.0).x; }

double SegmentedBody::BaseX() const { return AtArc(ArcLength()).x; }

double SegmentedBody::BaseRadius() const { return AtArc(ArcLength()).r; }

double SegmentedBody::Volume() const {
  double volume = 0.0;
  for (const MeridianSegment& segment : segments_) volume += segment.Volume();
  return volume;
}

double SegmentedBody::WettedArea() const {
  double area = 0.0;
  for (const MeridianSegment& segment : segments_) {
    area += segment.LateralArea();
  }
  return area;
}

}  // namespace dynderiv::geometry
