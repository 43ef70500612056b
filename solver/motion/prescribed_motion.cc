#include "solver/motion/prescribed_motion.h"

#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/numerics/gauss_legendre.h"

namespace dynderiv::motion {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

// Δ(t) = A·r(t)·sin(kt) and its first two derivatives.
struct Harmonic {
  HarmonicParams p;

  void Evaluate(double t, double* d, double* d1, double* d2) const {
    const double k = p.reduced_frequency;
    const double ramp = p.ramp_fraction * 2.0 * kPi / k;
    double r = 1.0, r1 = 0.0, r2 = 0.0;
    if (ramp > 0.0 && t < ramp) {
      const double s = std::max(t, 0.0) / ramp;
      r = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
      r1 = 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp;
      r2 = 60.0 * s * (1.0 + s * (-3.0 + 2.0 * s)) / (ramp * ramp);
    }
    const double sn = std::sin(k * t), cs = std::cos(k * t);
    *d = p.amplitude * r * sn;
    *d1 = p.amplitude * (r1 * sn + r * k * cs);
    *d2 = p.amplitude * (r2 * sn + 2.0 * r1 * k * cs - r * k * k * sn);
  }
};

class Pitch final : public PrescribedMotion {
 public:
  explicit Pitch(const HarmonicParams& p) : h_{p} {}
  double ReducedFrequency() const override { return h_.p.reduced_frequency; }
  MotionState At(double t) const override {
    MotionState s;
    s.t = t;
    double d, d1, d2;
    h_.Evaluate(t, &d, &d1, &d2);
    s.theta = h_.p.mean + d;
    s.theta_rate = d1;
    s.theta_acceleration = d2;
    s.alpha = s.theta;
    s.alpha_rate = d1;
    s.q = d1;
    return s;
  }

 private:
  Harmonic h_;
};

// The translation ż = sign·tan(Δ(t)) shared by plunge (sign −1) and flap
// (sign +1); z by composite Gauss (32 pieces per period).
class Translating : public PrescribedMotion {
 public:
  Translating(const HarmonicParams& p, double sign) : h_{p}, sign_(sign) {}
  double ReducedFrequency() const override { return h_.p.reduced_frequency; }

 protected:
  void Translate(double t, double d, double d1, MotionState* s) const {
    const double sec2 = 1.0 + std::tan(d) * std::tan(d);
    s->z_rate = sign_ * std::tan(d);
    s->z_acceleration = sign_ * sec2 * d1;
    const double period = 2.0 * kPi / h_.p.reduced_frequency;
    const int pieces =
        std::max(1, static_cast<int>(std::ceil(32.0 * t / period)));
    s->z = t > 0.0 ? numerics::CompositeGaussLegendre5(
                         0.0, t, pieces,
                         [this](double tau) {
                           double e, e1, e2;
                           h_.Evaluate(tau, &e, &e1, &e2);
                           return sign_ * std::tan(e);
                         })
                   : 0.0;
  }
  Harmonic h_;
  double sign_;
};

class Plunge final : public Translating {
 public:
  explicit Plunge(const HarmonicParams& p) : Translating(p, -1.0) {}
  MotionState At(double t) const override {
    MotionState s;
    s.t = t;
    double d, d1, d2;
    h_.Evaluate(t, &d, &d1, &d2);
    s.theta = h_.p.mean;
    Translate(t, d, d1, &s);
    s.alpha = h_.p.mean + d;  // θ0 + atan(−ż) = θ0 + Δ
    s.alpha_rate = d1;
    return s;
  }
};

class Flap final : public Translating {
 public:
  explicit Flap(const HarmonicParams& p) : Translating(p, 1.0) {}
  MotionState At(double t) const override {
    MotionState s;
    s.t = t;
    double d, d1, d2;
    h_.Evaluate(t, &d, &d1, &d2);
    s.theta = h_.p.mean + d;
    s.theta_rate = d1;
    s.theta_acceleration = d2;
    Translate(t, d, d1, &s);
    s.alpha = h_.p.mean;  // θ0 + Δ + atan(−tan Δ)
    s.q = d1;
    return s;
  }
};

class Fixed final : public PrescribedMotion {
 public:
  Fixed(double theta0, double q) : theta0_(theta0), q_(q) {}
  MotionState At(double t) const override {
    MotionState s;
    s.t = t;
    s.theta = theta0_;
    s.theta_rate = q_;  // frozen attitude, rate through the grid velocity
    s.alpha = theta0_;
    s.q = q_;
    return s;
  }

 private:
  double theta0_, q_;
};

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(message);
}

absl::StatusOr<HarmonicParams> Harmonics(const v1::HarmonicMotion& m,
                                         const char* kind) {
  const auto range = [&](const char* field, double value, double lo, double hi,
                         bool lo_open, const char* text) -> absl::Status {
    const bool ok = std::isfinite(value) && value <= hi &&
                    (lo_open ? value > lo : value >= lo);
    if (ok) return absl::OkStatus();
    return Invalid(absl::StrFormat("motion.%s.%s = %g is outside %s", kind,
                                   field, value, text));
  };
  if (auto s = range("mean_deg", m.mean_deg(), -30, 30, false, "[-30, 30]");
      !s.ok()) {
    return s;
  }
  if (auto s =
          range("amplitude_deg", m.amplitude_deg(), 0, 20, true, "(0, 20]");
      !s.ok()) {
    return s;
  }
  if (auto s = range("reduced_frequency", m.reduced_frequency(), 0, 5, true,
                     "(0, 5]");
      !s.ok()) {
    return s;
  }
  if (auto s = range("ramp_fraction", m.ramp_fraction(), 0, 1, false, "[0, 1]");
      !s.ok()) {
    return s;
  }
  HarmonicParams p;
  p.mean = m.mean_deg() * kDegToRad;
  p.amplitude = m.amplitude_deg() * kDegToRad;
  p.reduced_frequency = m.reduced_frequency();
  p.ramp_fraction = m.ramp_fraction();
  return p;
}

}  // namespace

flow::RigidPose PoseOf(const MotionState& s, const Eigen::Vector3d& pivot0) {
  flow::RigidPose pose;
  pose.rotation = flow::EulerRotation(s.theta, 0.0, 0.0);
  pose.pivot = pivot0 + Eigen::Vector3d(0.0, 0.0, s.z);
  pose.velocity = Eigen::Vector3d(0.0, 0.0, s.z_rate);
  pose.acceleration = Eigen::Vector3d(0.0, 0.0, s.z_acceleration);
  pose.angular_velocity = Eigen::Vector3d(0.0, s.theta_rate, 0.0);
  pose.angular_acceleration = Eigen::Vector3d(0.0, s.theta_acceleration, 0.0);
  return pose;
}

std::unique_ptr<PrescribedMotion> MakePitch(const HarmonicParams& p) {
  return std::make_unique<Pitch>(p);
}
std::unique_ptr<PrescribedMotion> MakePlunge(const HarmonicParams& p) {
  return std::make_unique<Plunge>(p);
}
std::unique_ptr<PrescribedMotion> MakeFlap(const HarmonicParams& p) {
  return std::make_unique<Flap>(p);
}
std::unique_ptr<PrescribedMotion> MakeRotary(double theta0, double q) {
  return std::make_unique<Fixed>(theta0, q);
}
std::unique_ptr<PrescribedMotion> MakeSteady(double theta0) {
  return std::make_unique<Fixed>(theta0, 0.0);
}

absl::StatusOr<std::unique_ptr<PrescribedMotion>> MotionFromSpec(
    const v1::MotionSpec& spec, double alpha_deg) {
  switch (spec.kind_case()) {
    case v1::MotionSpec::kSteady:
      return MakeSteady(alpha_deg * kDegToRad);
    case v1::MotionSpec::kPitch:
    case v1::MotionSpec::kPlunge:
    case v1::MotionSpec::kFlap: {
      const bool pitch = spec.kind_case() == v1::MotionSpec::kPitch;
      const bool plunge = spec.kind_case() == v1::MotionSpec::kPlunge;
      const char* kind = pitch ? "pitch" : plunge ? "plunge" : "flap";
      auto p = Harmonics(pitch    ? spec.pitch()
                         : plunge ? spec.plunge()
                                  : spec.flap(),
                         kind);
      if (!p.ok()) return p.status();
      if (pitch) return MakePitch(*p);
      if (plunge) return MakePlunge(*p);
      return MakeFlap(*p);
    }
    case v1::MotionSpec::kRotary: {
      const double q =
          spec.rotary().pitch_rate() == 0.0 ? 0.01 : spec.rotary().pitch_rate();
      if (!std::isfinite(q) || q <= 0.0 || q > 0.1) {
        return Invalid(
            absl::StrFormat("motion.rotary.pitch_rate = %g is outside (0, 0.1]",
                            spec.rotary().pitch_rate()));
      }
      return MakeRotary(alpha_deg * kDegToRad, q);
    }
    case v1::MotionSpec::kFree:
      return Invalid(
          "motion.free is a free vibration coupled to the flow, not a "
          "prescribed motion");
    case v1::MotionSpec::KIND_NOT_SET:
      break;
  }
  return Invalid(
      "motion: no kind is set; give one of steady, pitch, plunge, flap, "
      "rotary or free");
}

}  // namespace dynderiv::motion
