#ifndef DYNDERIV_SOLVER_RUN_CHECKPOINT_H_
#define DYNDERIV_SOLVER_RUN_CHECKPOINT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/motion/free_pitch_oscillator.h"

namespace dynderiv::run {

// Everything an unsteady run needs to continue bit-for-bit: both BDF2 time
// levels of the flow and the current one, the structural state of a free
// motion, the step counters, the identification's convergence memory, and
// the history so far (the identification of every later cycle reads it).
struct CheckpointState {
  uint64_t spec_fingerprint = 0;
  int64_t cells = 0;
  int step = 0;  // physical steps completed
  std::vector<double> u, u_n, u_nm1;
  double last_dt = 0.0;
  int stepper_steps = 0;
  bool has_oscillator = false;
  motion::FreePitchOscillator::Levels oscillator;
  // The derivatives of the last identified cycle (convergence test).
  int cycles_identified = 0;
  std::vector<double> last_values;
  // The run had met its convergence tolerance: resuming it only finishes.
  bool converged = false;
  // The history: time and each named channel.
  std::vector<double> time;
  std::vector<std::string> channel_names;
  std::vector<std::vector<double>> channels;
};

// Writes atomically: a temporary file beside `path`, fsync, rename over
// `path`, fsync of the directory. A reader sees the old checkpoint or the
// new one, never a torn one.
absl::Status WriteCheckpoint(const std::string& path,
                             const CheckpointState& state);

// NOT_FOUND when there is no checkpoint; DATA_LOSS naming the file when it
// is truncated, corrupt (checksum) or of another format version.
absl::StatusOr<CheckpointState> ReadCheckpoint(const std::string& path);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_CHECKPOINT_H_
