#ifndef DYNDERIV_SOLVER_MOTION_FREE_COUPLING_H_
#define DYNDERIV_SOLVER_MOTION_FREE_COUPLING_H_

#include "solver/motion/free_pitch_oscillator.h"
#include "solver/motion/prescribed_motion.h"

namespace dynderiv::motion {

// Strong coupling of a free oscillator with the flow inside one physical
// step: after every inner iteration the moment of the latest flow moves
// the structure, and the grid follows, until the structure has stopped
// changing. The moment handed to the structure is relaxed by Aitken's Δ²
// factor (Irons & Tuck 1969; Küttler & Wall, Comput. Mech. 43, 2008),
// reset every step: a light structure fed the moments of a flow still far
// from convergence would otherwise swing the grid until the flow breaks
// down.
//
// Knows nothing of the flow: the caller measures the moment at state()
// and hands it to Update.
class FreeCoupling {
 public:
  // REQUIRES: `oscillator` outlives this object.
  explicit FreeCoupling(FreePitchOscillator& oscillator)
      : oscillator_(oscillator) {}

  // Starts a step of size dt from the oscillator's accepted level; the
  // returned predictor is where the grid goes first.
  // REQUIRES: dt > 0.
  const MotionState& Begin(double dt);

  // `measured_cm`: the moment of the latest flow about state(). Moves the
  // trial state on and returns true once it changes by no more than 1e-4
  // of the step's predicted increment of θ.
  // REQUIRES: Begin was called for this step.
  bool Update(double measured_cm);

  // The trial state the grid should be at now.
  const MotionState& state() const { return state_; }

 private:
  FreePitchOscillator& oscillator_;
  MotionState state_;
  double increment_scale_ = 1e-12;
  double used_moment_ = 0.0;
  double previous_residual_ = 0.0;
  double omega_ = 0.5;
  bool first_ = true;
};

}  // namespace dynderiv::motion

#endif  // DYNDERIV_SOLVER_MOTION_FREE_COUPLING_H_
