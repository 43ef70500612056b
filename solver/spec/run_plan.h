#ifndef DYNDERIV_SOLVER_SPEC_RUN_PLAN_H_
#define DYNDERIV_SOLVER_SPEC_RUN_PLAN_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/ident/derivative.h"
#include "solver/ident/forced_problem.h"
#include "solver/motion/prescribed_motion.h"

namespace dynderiv::spec {

enum class MotionKind { kSteady, kRotary, kPitch, kPlunge, kFlap, kFree };
// numerics.time_method.
enum class TimeMethod { kDualTime, kHarmonicBalance };

// "steady", "rotary", "pitch", "plunge", "flap", "free".
const char* MotionKindName(MotionKind kind);

// The time-stepping and identification side of a case, validated, from a
// spec with its defaults applied (the flow side is FlowSetup). Everything a
// run needs to decide how long to go on and when to stop. The values come
// from the spec only; no member has a default of its own.
struct RunPlan {
  MotionKind kind = MotionKind::kSteady;
  // Prescribed motions (everything but free).
  std::unique_ptr<motion::PrescribedMotion> motion;
  // Harmonic motions.
  double reduced_frequency = 0.0;
  double amplitude_deg = 0.0;
  double mean_deg = 0.0;
  int steps_per_cycle = 0;  // dual_time
  TimeMethod time_method = TimeMethod::kDualTime;
  // harmonic_balance: N (2N + 1 instants) and the stabilizing diagonal in
  // units of N·ω.
  int harmonics = 0;
  double harmonic_diagonal = 0.0;
  // The instants as a multiple of 2N + 1 (1: collocation; above, the
  // residual projected onto N harmonics).
  double harmonic_oversampling = 0.0;
  int min_cycles = 0;
  int max_cycles = 0;
  int transient_cycles = -1;  // −1: detect
  double convergence_tolerance = 0.0;
  double periodicity_tolerance = 0.0;
  double harmonic_warning_ratio = 0.0;
  // Rotary: the |q·Lref/V∞| of the ±q pair.
  double pitch_rate = 0.0;
  // Free vibration.
  double initial_theta = 0.0;  // radians
  double initial_rate = 0.0;
  double inertia = 0.0;
  double damping = 0.0;
  double duration = 0.0;
  // Physical time step in t* (harmonic: one cycle / steps_per_cycle) and
  // the most steps the run can take.
  double time_step = 0.0;
  int max_steps = 0;
  // Physical steps between checkpoints.
  int checkpoint_interval = 0;
  std::vector<std::string> methods;
  ident::Normalization normalization = ident::Normalization::kLOverV;
  std::vector<std::string> warnings;
};

// REQUIRES: defaults applied (ApplyDefaults).
// Validates the motion, the unsteady numerics and the identification
// controls: INVALID_ARGUMENT with a violation for every bad field
// (motion.pitch.amplitude_deg = 25 is outside (0, 20], numerics
// .steps_per_cycle = 10 resolves fewer than 16 steps per cycle, motion.free
// .inertia = 0 must be > 0, identification.methods: unknown method …).
absl::StatusOr<RunPlan> MakeRunPlan(const v1::CaseSpec& spec);

// identification.normalization as the identification's enum.
ident::Normalization NormalizationOf(const v1::IdentificationSpec& spec);

// Forced-identification options for a history without a case spec
// (`dynderiv identify`): the thresholds a case gets by default.
ident::ForcedOptions DefaultForcedOptions();

// The forced-motion identification options of a plan (pitch, plunge, flap).
ident::ForcedOptions ForcedOptionsOf(const RunPlan& plan);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_RUN_PLAN_H_
