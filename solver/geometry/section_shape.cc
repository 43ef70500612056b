#include "solver/geometry/section_shape.h"

#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/numerics/gauss_legendre.h"
#include "solver/status/field_violation.h"

namespace dynderiv::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxThicknessRatio = 0.3;

// Symmetric double wedge, maximum thickness t at mid-chord.
class DiamondSection final : public SectionShape {
 public:
  DiamondSection(double chord, double t) : SectionShape(chord), t_(t) {}
  double Area() const override { return 0.5 * t_ * Chord() * Chord(); }

 protected:
  double HalfThickness(double xi) const override {
    return t_ * std::min(xi, 1.0 - xi);
  }
  // At the ridge the mean of the one-sided slopes, so that the normal there
  // is the bisector.
  double HalfThicknessSlope(double xi) const override {
    if (std::abs(xi - 0.5) < 1e-12) return 0.0;
    return xi < 0.5 ? t_ : -t_;
  }

 private:
  double t_;
};

// Symmetric biconvex: two circular arcs of sagitta t/2.
class BiconvexSection final : public SectionShape {
 public:
  BiconvexSection(double chord, double t)
      : SectionShape(chord),
        sagitta_(0.5 * t),
        radius_((0.25 + sagitta_ * sagitta_) / (2.0 * sagitta_)) {}
  double Area() const override {
    // Two circular segments of half-chord 1/2.
    const double d = radius_ - sagitta_;
    const double segment = radius_ * radius_ * std::acos(d / radius_) - d * 0.5;
    return 2.0 * segment * Chord() * Chord();
  }

 protected:
  double HalfThickness(double xi) const override {
    const double dx = xi - 0.5;
    return std::sqrt(radius_ * radius_ - dx * dx) - (radius_ - sagitta_);
  }
  double HalfThicknessSlope(double xi) const override {
    const double dx = xi - 0.5;
    return -dx / std::sqrt(radius_ * radius_ - dx * dx);
  }

 private:
  double sagitta_;
  double radius_;
};

// NACA 4-digit section (Abbott & von Doenhoff, "Theory of Wing Sections",
// 1959, §6.4) with the closed-trailing-edge thickness coefficient −0.1036,
// so the O-grid contour closes at the trailing edge.
class Naca4Section final : public SectionShape {
 public:
  Naca4Section(double chord, double m, double p, double t)
      : SectionShape(chord), m_(m), p_(p), t_(t) {}

 protected:
  double HalfThickness(double xi) const override {
    return 5.0 * t_ *
           (0.2969 * std::sqrt(xi) +
            xi * (-0.1260 + xi * (-0.3516 + xi * (0.2843 - 0.1036 * xi))));
  }
  double HalfThicknessSlope(double xi) const override {
    return 5.0 * t_ *
           (0.5 * 0.2969 / std::sqrt(xi) - 0.1260 +
            xi * (-2.0 * 0.3516 + xi * (3.0 * 0.2843 - 4.0 * 0.1036 * xi)));
  }
  double Camber(double xi) const override {
    if (m_ == 0.0) return 0.0;
    return xi < p_ ? m_ / (p_ * p_) * (2.0 * p_ * xi - xi * xi)
                   : m_ / ((1 - p_) * (1 - p_)) *
                         (1.0 - 2.0 * p_ + 2.0 * p_ * xi - xi * xi);
  }
  double CamberSlope(double xi) const override {
    if (m_ == 0.0) return 0.0;
    return xi < p_ ? 2.0 * m_ / (p_ * p_) * (p_ - xi)
                   : 2.0 * m_ / ((1 - p_) * (1 - p_)) * (p_ - xi);
  }
  double CamberCurvature(double xi) const override {
    if (m_ == 0.0) return 0.0;
    return xi < p_ ? -2.0 * m_ / (p_ * p_) : -2.0 * m_ / ((1 - p_) * (1 - p_));
  }
  bool RoundLeadingEdge() const override { return true; }

 private:
  double m_, p_, t_;
};

}  // namespace

void SectionShape::Surface(double xi, double side, double* x, double* y,
                           double* tx, double* ty) const {
  const double yt = HalfThickness(xi), slope = CamberSlope(xi);
  const double theta = std::atan(slope);
  const double dtheta = CamberCurvature(xi) / (1.0 + slope * slope);
  const double st = std::sin(theta), ct = std::cos(theta);
  *x = xi - side * yt * st;
  *y = Camber(xi) + side * yt * ct;
  const double dyt = HalfThicknessSlope(xi);
  *tx = 1.0 - side * (dyt * st + yt * ct * dtheta);
  *ty = slope + side * (dyt * ct - yt * st * dtheta);
}

ContourPoint SectionShape::AtParameter(double u) const {
  // Upper surface for u < 1/2 (ξ decreasing), lower for u > 1/2.
  const bool upper = u < 0.5;
  const double side = upper ? 1.0 : -1.0;
  double xi = 0.5 * (1.0 + std::cos(2.0 * kPi * u));
  if (u <= 0.0 || u >= 1.0) xi = 1.0;
  if (u == 0.5) xi = 0.0;
  ContourPoint p;
  double tx, ty;
  if (xi == 0.0 || xi == 1.0) {
    // Edges: the exact point, and the bisector of the two one-sided normals
    // (the camber line's backward or forward direction for a round nose).
    double xu, yu, txu, tyu, xl, yl, txl, tyl;
    if (xi == 0.0 && RoundLeadingEdge()) {
      const double slope = CamberSlope(0.0);
      const double norm = std::hypot(1.0, slope);
      p.x = 0.0;
      p.y = Camber(0.0) * Chord();
      p.normal_x = -1.0 / norm;
      p.normal_y = -slope / norm;
      return p;
    }
    Surface(xi, 1.0, &xu, &yu, &txu, &tyu);
    Surface(xi, -1.0, &xl, &yl, &txl, &tyl);
    // Outward normals of the counterclockwise contour: (t_y, −t_x) for the
    // direction of travel; the upper side is travelled towards −ξ.
    const double nu = std::hypot(txu, tyu), nl = std::hypot(txl, tyl);
    double nx = -tyu / nu + tyl / nl;
    double ny = txu / nu - txl / nl;
    const double norm = std::hypot(nx, ny);
    p.x = xu * Chord();
    p.y = yu * Chord();
    p.normal_x = nx / norm;
    p.normal_y = ny / norm;
    return p;
  }
  double x, y;
  Surface(xi, side, &x, &y, &tx, &ty);
  // Travel direction: −dP/dξ on the upper side, +dP/dξ on the lower side.
  if (upper) {
    tx = -tx;
    ty = -ty;
  }
  const double norm = std::hypot(tx, ty);
  p.x = x * Chord();
  p.y = y * Chord();
  p.normal_x = ty / norm;
  p.normal_y = -tx / norm;
  return p;
}

double SectionShape::Area() const {
  // ∫ 2·yt dξ with the substitution ξ = (1 − cos β)/2, which removes the √ξ
  // singularity of a round nose; the camber offsets leave the area unchanged
  // to second order in thickness × camber slope.
  const double integral =
      numerics::CompositeGaussLegendre5(0.0, kPi, 256, [this](double beta) {
        return HalfThickness(0.5 * (1.0 - std::cos(beta))) * std::sin(beta);
      });
  return integral * Chord() * Chord();
}

absl::StatusOr<std::unique_ptr<SectionShape>> MakeSection(
    const SectionParams& params) {
  if (!std::isfinite(params.chord) || params.chord <= 0.0) {
    return InvalidField("chord", FieldValue(params.chord),
                        "must be a finite number > 0");
  }
  if (params.shape == SectionParams::Shape::kNaca4Digit) {
    const std::string& d = params.naca_digits;
    if (d.size() != 4 || !absl::ascii_isdigit(d[0]) ||
        !absl::ascii_isdigit(d[1]) || !absl::ascii_isdigit(d[2]) ||
        !absl::ascii_isdigit(d[3])) {
      return InvalidField("naca_digits", absl::StrCat("\"", d, "\""),
                          "must be four digits, e.g. \"0012\"");
    }
    const double m = (d[0] - '0') / 100.0, p = (d[1] - '0') / 10.0;
    const double t = ((d[2] - '0') * 10 + (d[3] - '0')) / 100.0;
    if (t <= 0.0 || t > kMaxThicknessRatio) {
      return InvalidField(
          "naca_digits", absl::StrCat("\"", d, "\""),
          absl::StrFormat("thickness %g %% of chord is outside (0, 30]",
                          100.0 * t));
    }
    if (m > 0.0 && (p <= 0.0 || p >= 1.0)) {
      return InvalidField("naca_digits", absl::StrCat("\"", d, "\""),
                          "a cambered section needs the camber position "
                          "digit in 1..9");
    }
    return std::make_unique<Naca4Section>(params.chord, m, p, t);
  }
  const double t = params.thickness_ratio;
  if (!std::isfinite(t) || t <= 0.0 || t > kMaxThicknessRatio) {
    return InvalidField(
        "thickness_ratio", FieldValue(t),
        absl::StrFormat("must be in (0, %g]", kMaxThicknessRatio));
  }
  if (params.shape == SectionParams::Shape::kBiconvex) {
    return std::make_unique<BiconvexSection>(params.chord, t);
  }
  return std::make_unique<DiamondSection>(params.chord, t);
}

}  // namespace dynderiv::geometry
