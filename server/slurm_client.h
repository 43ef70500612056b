#ifndef DYNDERIV_SERVER_SLURM_CLIENT_H_
#define DYNDERIV_SERVER_SLURM_CLIENT_H_

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::server {

struct SlurmJobRequest {
  std::string name;         // --job-name
  std::string script_path;  // the batch script
  std::string output_path;  // --output (stdout and stderr of the job)
  std::string work_dir;     // --chdir
  int cpus = 1;             // --cpus-per-task
  int time_limit_minutes = 60;
  std::string partition;  // each: "" leaves Slurm's default
  std::string account;
  std::string qos;
  std::vector<std::string> extra_args;  // more sbatch options, as given
};

// A job as Slurm reports it: its state (PENDING, RUNNING, COMPLETED,
// TIMEOUT, ...; "CANCELLED by 0" is reported as CANCELLED) and the reason
// Slurm gives ("None" dropped).
struct SlurmJobState {
  std::string state;
  std::string reason;
};

// Whether a job in `state` has ended for good.
bool IsEndedSlurmState(absl::string_view state);

// The cluster as the executor uses it. An interface so the executor's
// policy (requeue, retry limit, reconciliation) can be tested against a
// scripted cluster as well as the real one.
class SlurmClient {
 public:
  virtual ~SlurmClient() = default;
  // The new job's id. UNAVAILABLE when the controller cannot be reached,
  // INVALID_ARGUMENT (with sbatch's message) when the job is refused.
  virtual absl::StatusOr<std::string> Submit(const SlurmJobRequest& job) = 0;
  // The jobs Slurm still knows among `job_ids` (a job it has forgotten is
  // absent), in one query of the controller and, for jobs it no longer
  // holds, one of the accounting database where there is one.
  virtual absl::StatusOr<std::map<std::string, SlurmJobState>> Query(
      const std::vector<std::string>& job_ids) = 0;
  virtual absl::Status Cancel(const std::string& job_id) = 0;
};

// Through Slurm's commands (sbatch, squeue, sacct, scancel), which every
// cluster has and whose output formats are stable across releases; see
// docs/slurm.md for why not libslurm or slurmrestd. The commands find the
// cluster the usual way (SLURM_CONF, /etc/slurm).
class SlurmCommands : public SlurmClient {
 public:
  explicit SlurmCommands(
      std::chrono::milliseconds timeout = std::chrono::seconds(60))
      : timeout_(timeout) {}

  absl::StatusOr<std::string> Submit(const SlurmJobRequest& job) override;
  absl::StatusOr<std::map<std::string, SlurmJobState>> Query(
      const std::vector<std::string>& job_ids) override;
  absl::Status Cancel(const std::string& job_id) override;

 private:
  const std::chrono::milliseconds timeout_;
};

// The sbatch command line of a job (without the program name).
std::vector<std::string> SbatchArguments(const SlurmJobRequest& job);
// `sbatch --parsable` prints "id" or "id;cluster": the id, or
// INVALID_ARGUMENT when there is none.
absl::StatusOr<std::string> ParseSbatchJobId(absl::string_view out);
// Lines "id|state|reason" (squeue -o '%i|%T|%r', sacct -P -o
// JobID,State,Reason) into states; lines of job steps ("12.batch") are
// left out.
std::map<std::string, SlurmJobState> ParseJobStates(absl::string_view out);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SLURM_CLIENT_H_
