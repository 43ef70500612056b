#ifndef DYNDERIV_SOLVER_RUN_STEP_PLUGIN_H_
#define DYNDERIV_SOLVER_RUN_STEP_PLUGIN_H_

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "solver/motion/free_pitch_oscillator.h"
#include "solver/run/cycle_convergence.h"
#include "solver/run/run_history.h"
#include "solver/run/run_observer.h"
#include "solver/time/dual_time_stepper.h"

namespace dynderiv::run {

// The state of an unsteady run between two physical steps, as plugins see
// it: everything a bit-for-bit continuation needs.
struct UnsteadyState {
  int step = 0;  // physical steps completed
  int64_t cells = 0;
  const std::vector<double>* u = nullptr;
  const time::DualTimeStepper* stepper = nullptr;
  const motion::FreePitchOscillator* oscillator = nullptr;  // free motion
  const CycleConvergence* convergence = nullptr;
  const RunHistory* history = nullptr;
};

// Plugins that take part in an unsteady run (PyFR's plugin pattern), as
// opposed to RunObservers, which only watch: a plugin may end the run
// with an error, and one that keeps state serialises it into (and
// restores it from) the checkpoint. The run calls them in order, on its
// own thread.
class StepPlugin {
 public:
  virtual ~StepPlugin() = default;
  // Each new sample, before it is recorded or shown to any observer: an
  // error ends the run with nothing of this step recorded.
  virtual absl::Status CheckSample(const StepSample& /*sample*/) {
    return absl::OkStatus();
  }
  // After each recorded physical step (and its cycle's identification).
  virtual absl::Status AfterStep(const UnsteadyState& /*state*/) {
    return absl::OkStatus();
  }
  // The run stops early (cancelled) at this state.
  virtual absl::Status OnStop(const UnsteadyState& /*state*/) {
    return absl::OkStatus();
  }
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_STEP_PLUGIN_H_
