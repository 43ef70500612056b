#ifndef DYNDERIV_SOLVER_MOTION_FREE_PITCH_OSCILLATOR_H_
#define DYNDERIV_SOLVER_MOTION_FREE_PITCH_OSCILLATOR_H_

#include "solver/motion/prescribed_motion.h"

namespace dynderiv::motion {

// The structural side of single-degree-of-freedom free pitch vibration,
// nondimensional: I*·θ'' + c*·θ' = Cm(t*) (the free-vibration model of
// Liu et al., Math. Probl. Eng. 2015). The equation is integrated with the
// same BDF2 as the flow (BDF1 on the first step and after a change of Δt),
// written as the first-order system θ' = ω, I*·ω' + c*·ω = Cm; both lines
// are linear in the unknowns, so for a given moment the new level is exact.
//
// Strong coupling: each inner iteration of a physical step calls Trial with
// the latest moment and moves the grid to the returned state; Accept ends
// the step. A linear Cm model in place of the flow makes this the exact
// BDF2 solution of the damped oscillator (the test seam).
class FreePitchOscillator {
 public:
  // REQUIRES: inertia > 0, damping >= 0.
  FreePitchOscillator(double inertia, double damping, double theta0,
                      double rate0);

  // The moment of the released state, once the flow there is known: it
  // sets θ''(0) and the first step's predictor.
  void SetInitialMoment(double cm);

  // Starts a step of size dt from the last accepted level; the first trial
  // state is that of the last accepted moment (a predictor).
  // REQUIRES: dt > 0.
  MotionState BeginStep(double dt);
  // The state at the new level when the moment there is `cm`.
  MotionState Trial(double cm);
  // Makes the last trial the accepted level.
  void Accept();

  // The accepted state (t, θ, θ', θ'').
  MotionState Current() const;

  // Everything needed to continue bit-for-bit (checkpoints).
  struct Levels {
    double t = 0.0;
    double theta_n = 0.0, rate_n = 0.0, acceleration_n = 0.0;
    double theta_nm1 = 0.0, rate_nm1 = 0.0;
    double moment_n = 0.0;
    double last_dt = 0.0;
    int steps = 0;
  };
  const Levels& levels() const { return levels_; }
  void Restore(const Levels& levels) { levels_ = levels; }

 private:
  double inertia_, damping_;
  Levels levels_;
  // The step under way.
  double dt_ = 0.0;
  double a0_ = 1.0, a1_ = -1.0, a2_ = 0.0;
  MotionState trial_;
  double trial_moment_ = 0.0;
};

}  // namespace dynderiv::motion

#endif  // DYNDERIV_SOLVER_MOTION_FREE_PITCH_OSCILLATOR_H_
