#include "solver/motion/prescribed_motion.h"

#include <cmath>
#include <numbers>

#include "solver/numerics/gauss_legendre.h"

namespace dynderiv::motion {
namespace {

constexpr double kPi = std::numbers::pi;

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

}  // namespace dynderiv::motion
