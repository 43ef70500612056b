#include "solver/motion/free_coupling.h"

#include <algorithm>
#include <cmath>

namespace dynderiv::motion {

const MotionState& FreeCoupling::Begin(double dt) {
  state_ = oscillator_.BeginStep(dt);
  increment_scale_ =
      std::max(std::abs(state_.theta - oscillator_.Current().theta), 1e-12);
  used_moment_ = oscillator_.levels().moment_n;  // the predictor's moment
  previous_residual_ = 0.0;
  omega_ = 0.5;
  first_ = true;
  return state_;
}

bool FreeCoupling::Update(double measured_cm) {
  const double r = measured_cm - used_moment_;
  if (!first_ && r != previous_residual_) {
    omega_ = std::clamp(-omega_ * previous_residual_ / (r - previous_residual_),
                        0.05, 1.0);
  }
  first_ = false;
  previous_residual_ = r;
  used_moment_ += omega_ * r;
  const MotionState next = oscillator_.Trial(used_moment_);
  const bool settled =
      std::abs(next.theta - state_.theta) <= 1e-4 * increment_scale_;
  state_ = next;
  return settled;
}

}  // namespace dynderiv::motion
