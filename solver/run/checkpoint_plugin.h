#ifndef DYNDERIV_SOLVER_RUN_CHECKPOINT_PLUGIN_H_
#define DYNDERIV_SOLVER_RUN_CHECKPOINT_PLUGIN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/run/checkpoint.h"
#include "solver/run/run_observer.h"
#include "solver/run/step_plugin.h"

namespace dynderiv::run {

// Writes the run's state to one checkpoint file every `interval` physical
// steps and when the run stops early, and reads it back for a resume.
// Observers hear OnCheckpoint once the file holds a step (the daemon's
// store commits its samples up to there).
class CheckpointPlugin : public StepPlugin {
 public:
  // REQUIRES: !path.empty(), interval >= 1; `observers` outlives this.
  CheckpointPlugin(std::string path, uint64_t spec_fingerprint, int interval,
                   const std::vector<RunObserver*>& observers)
      : path_(std::move(path)),
        spec_fingerprint_(spec_fingerprint),
        interval_(interval),
        observers_(observers) {}

  absl::Status AfterStep(const UnsteadyState& state) override {
    if (state.step % interval_ != 0) return absl::OkStatus();
    return Write(state);
  }
  absl::Status OnStop(const UnsteadyState& state) override {
    return Write(state);
  }

  // The step of the last checkpoint written by this run (-1: none).
  int last_step() const { return last_step_; }

  // The checkpoint of this case: NOT_FOUND / DATA_LOSS from ReadCheckpoint,
  // FAILED_PRECONDITION when it belongs to another spec or grid (the
  // fingerprint, the cell count, the motion kind or the state size differ).
  absl::StatusOr<CheckpointState> Load(int64_t cells, bool free,
                                       size_t state_size) const;

 private:
  absl::Status Write(const UnsteadyState& state);

  std::string path_;
  uint64_t spec_fingerprint_;
  int interval_;
  const std::vector<RunObserver*>& observers_;
  int last_step_ = -1;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_CHECKPOINT_PLUGIN_H_
