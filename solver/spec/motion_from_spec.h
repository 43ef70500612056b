#ifndef DYNDERIV_SOLVER_SPEC_MOTION_FROM_SPEC_H_
#define DYNDERIV_SOLVER_SPEC_MOTION_FROM_SPEC_H_

#include <memory>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/motion/prescribed_motion.h"

namespace dynderiv::spec {

// REQUIRES: defaults applied.
// The case spec's prescribed motion: a violation for every bad field of
// the harmonic motion (motion.pitch.amplitude_deg = 25 is outside
// (0, 20], …) or the rotary rate. `free` motions are not prescribed and
// are refused here. `alpha_deg` (flow.alpha_deg) is the attitude of steady
// and rotary cases.
absl::StatusOr<std::unique_ptr<motion::PrescribedMotion>> MotionFromSpec(
    const v1::MotionSpec& spec, double alpha_deg);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_MOTION_FROM_SPEC_H_
