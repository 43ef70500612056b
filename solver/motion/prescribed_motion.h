#ifndef DYNDERIV_SOLVER_MOTION_PRESCRIBED_MOTION_H_
#define DYNDERIV_SOLVER_MOTION_PRESCRIBED_MOTION_H_

#include <Eigen/Core>
#include <memory>

#include "solver/flow/flow_block.h"

namespace dynderiv::motion {

// The state of a prescribed motion at one instant, nondimensional
// (t* = t·V∞/Lref, rates per unit t*, lengths / Lref). The freestream is
// along +x at zero incidence; the body is pitched by θ (nose-up positive,
// about the moment centre) and its moment centre is displaced by z (up).
// The angle of attack is θ plus the angle of the relative wind,
// α = θ + atan(−ż), and q = θ̇.
struct MotionState {
  double t = 0.0;
  double theta = 0.0, theta_rate = 0.0, theta_acceleration = 0.0;
  double z = 0.0, z_rate = 0.0, z_acceleration = 0.0;
  double alpha = 0.0, alpha_rate = 0.0;
  double q = 0.0;
};

// The rigid pose of the grid for a motion state: rotation R_y(θ) about the
// moment centre `pivot0` (reference position), which moves to
// pivot0 + (0, 0, z).
flow::RigidPose PoseOf(const MotionState& s, const Eigen::Vector3d& pivot0);

// A motion whose kinematics are analytic functions of time (DESIGN.md
// "Motions"): forced pitching, plunging and flapping (pure rotary) with an
// optional smooth ramp-in of the amplitude, the quasi-steady rotary motion,
// and no motion at all.
class PrescribedMotion {
 public:
  virtual ~PrescribedMotion() = default;
  virtual MotionState At(double t) const = 0;
  // Angular frequency k (0 for steady and rotary).
  virtual double ReducedFrequency() const { return 0.0; }
};

// Harmonic parameters in radians; k = ω·Lref/V∞.
struct HarmonicParams {
  double mean = 0.0;
  double amplitude = 0.0;
  double reduced_frequency = 0.0;
  // Ramp-in over this fraction of the first period, [0, 1]: the amplitude
  // grows as the quintic smoothstep 10s³ − 15s⁴ + 6s⁵ (continuous to the
  // second derivative, so the wall's acceleration is too).
  double ramp_fraction = 0.0;
};

// θ = θ0 + θm·r(t)·sin(kt) about the moment centre; no translation: α = θ.
std::unique_ptr<PrescribedMotion> MakePitch(const HarmonicParams& p);
// Attitude fixed at θ0; the moment centre moves with ż = −tan(Δα(t)) so that
// α = θ0 + Δα(t) exactly, Δα = αm·r(t)·sin(kt). (Only ż and z̈ reach the
// flow; z itself is integrated by Gauss quadrature.)
std::unique_ptr<PrescribedMotion> MakePlunge(const HarmonicParams& p);
// θ as in pitch, plus ż = tan(θ − θ0) so that α stays θ0: q alone.
std::unique_ptr<PrescribedMotion> MakeFlap(const HarmonicParams& p);
// A frozen attitude θ0 with the constant pitch rate q imposed through the
// grid velocities (quasi-steady rotary motion; a steady solve).
std::unique_ptr<PrescribedMotion> MakeRotary(double theta0, double q);
// Fixed attitude θ0.
std::unique_ptr<PrescribedMotion> MakeSteady(double theta0);

}  // namespace dynderiv::motion

#endif  // DYNDERIV_SOLVER_MOTION_PRESCRIBED_MOTION_H_
