#include "solver/motion/free_pitch_oscillator.h"

namespace dynderiv::motion {
namespace {

MotionState PitchState(double t, double theta, double rate,
                       double acceleration) {
  MotionState s;
  s.t = t;
  s.theta = theta;
  s.theta_rate = rate;
  s.theta_acceleration = acceleration;
  s.alpha = theta;
  s.alpha_rate = rate;
  s.q = rate;
  return s;
}

}  // namespace

FreePitchOscillator::FreePitchOscillator(double inertia, double damping,
                                         double theta0, double rate0)
    : inertia_(inertia), damping_(damping) {
  levels_.theta_n = levels_.theta_nm1 = theta0;
  levels_.rate_n = levels_.rate_nm1 = rate0;
  // The moment at release is not known until the flow has been evaluated;
  // the first predictor uses the structural damping alone.
  levels_.acceleration_n = -damping * rate0 / inertia;
}

void FreePitchOscillator::SetInitialMoment(double cm) {
  levels_.moment_n = cm;
  levels_.acceleration_n = (cm - damping_ * levels_.rate_n) / inertia_;
}

MotionState FreePitchOscillator::BeginStep(double dt) {
  dt_ = dt;
  const bool bdf2 = levels_.steps > 0 && dt == levels_.last_dt;
  if (bdf2) {
    a0_ = 1.5, a1_ = -2.0, a2_ = 0.5;
  } else {
    a0_ = 1.0, a1_ = -1.0, a2_ = 0.0;
  }
  return Trial(levels_.moment_n);
}

MotionState FreePitchOscillator::Trial(double cm) {
  const Levels& l = levels_;
  const double m = inertia_ / dt_;
  // I*·(a0·ω + a1·ωⁿ + a2·ωⁿ⁻¹)/Δt + c*·ω = Cm, then θ from θ' = ω.
  const double rate =
      (cm - m * (a1_ * l.rate_n + a2_ * l.rate_nm1)) / (a0_ * m + damping_);
  const double theta = (dt_ * rate - a1_ * l.theta_n - a2_ * l.theta_nm1) / a0_;
  const double acceleration = (cm - damping_ * rate) / inertia_;
  trial_ = PitchState(l.t + dt_, theta, rate, acceleration);
  trial_moment_ = cm;
  return trial_;
}

void FreePitchOscillator::Accept() {
  Levels& l = levels_;
  l.theta_nm1 = l.theta_n;
  l.rate_nm1 = l.rate_n;
  l.theta_n = trial_.theta;
  l.rate_n = trial_.theta_rate;
  l.acceleration_n = trial_.theta_acceleration;
  l.moment_n = trial_moment_;
  l.t = trial_.t;
  l.last_dt = dt_;
  ++l.steps;
}

MotionState FreePitchOscillator::Current() const {
  return PitchState(levels_.t, levels_.theta_n, levels_.rate_n,
                    levels_.acceleration_n);
}

}  // namespace dynderiv::motion
