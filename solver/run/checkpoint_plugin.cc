#include "solver/run/checkpoint_plugin.h"

#include "absl/strings/str_cat.h"
#include "solver/status/status_macros.h"

namespace dynderiv::run {

absl::Status CheckpointPlugin::Write(const UnsteadyState& state) {
  CheckpointState cp;
  cp.spec_fingerprint = spec_fingerprint_;
  cp.cells = state.cells;
  cp.step = state.step;
  cp.u = *state.u;
  cp.u_n = state.stepper->previous();
  cp.u_nm1 = state.stepper->before_previous();
  cp.last_dt = state.stepper->last_dt();
  cp.stepper_steps = state.stepper->steps_taken();
  cp.has_oscillator = state.oscillator != nullptr;
  if (cp.has_oscillator) cp.oscillator = state.oscillator->levels();
  const CycleConvergence::State& convergence = state.convergence->state();
  cp.cycles_identified = convergence.cycles_identified;
  cp.last_values = convergence.last_values;
  cp.converged = convergence.converged;
  const ident::TimeHistory& history = state.history->view();
  cp.time = history.time();
  for (const std::string& name : history.ChannelNames()) {
    cp.channel_names.push_back(name);
    cp.channels.push_back(history.Channel(name));
  }
  RETURN_IF_ERROR(WriteCheckpoint(path_, cp));
  last_step_ = state.step;
  for (RunObserver* o : observers_) o->OnCheckpoint(state.step);
  return absl::OkStatus();
}

absl::StatusOr<CheckpointState> CheckpointPlugin::Load(
    int64_t cells, bool free, size_t state_size) const {
  ASSIGN_OR_RETURN(auto cp, ReadCheckpoint(path_));
  if (cp.spec_fingerprint != spec_fingerprint_ || cp.cells != cells ||
      cp.has_oscillator != free || cp.u.size() != state_size) {
    return absl::FailedPreconditionError(absl::StrCat(
        path_,
        ": the checkpoint belongs to another case (spec or grid differs); "
        "run without --resume to start over"));
  }
  return cp;
}

}  // namespace dynderiv::run
