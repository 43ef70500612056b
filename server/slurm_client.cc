#include "server/slurm_client.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "server/command_runner.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

std::string Trimmed(absl::string_view s) {
  return std::string(absl::StripAsciiWhitespace(s));
}

// What a command said on failure, on one line.
std::string Said(const CommandOutput& o) {
  std::string text = Trimmed(o.err.empty() ? o.out : o.err);
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  return text;
}

// sbatch and squeue print this when slurmctld cannot be reached.
bool ControllerDown(const CommandOutput& o) {
  return absl::StrContains(o.err, "Unable to contact slurm controller") ||
         absl::StrContains(o.err, "Socket timed out") ||
         absl::StrContains(o.err, "Connection refused");
}

}  // namespace

bool IsEndedSlurmState(absl::string_view state) {
  for (absl::string_view ended :
       {"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "NODE_FAIL", "PREEMPTED",
        "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE", "REVOKED", "SPECIAL_EXIT"}) {
    if (state == ended) return true;
  }
  return false;
}

std::vector<std::string> SbatchArguments(const SlurmJobRequest& job) {
  std::vector<std::string> args = {
      "--parsable",
      absl::StrCat("--job-name=", job.name),
      absl::StrCat("--cpus-per-task=", job.cpus),
      "--ntasks=1",
      "--nodes=1",
      absl::StrCat("--time=", job.time_limit_minutes),
      absl::StrCat("--output=", job.output_path),
      absl::StrCat("--chdir=", job.work_dir),
      // The job is resubmitted by the daemon (with a new token) when it
      // dies; Slurm's own requeue would rerun a token already retired.
      "--no-requeue",
  };
  if (!job.partition.empty()) {
    args.push_back(absl::StrCat("--partition=", job.partition));
  }
  if (!job.account.empty()) {
    args.push_back(absl::StrCat("--account=", job.account));
  }
  if (!job.qos.empty()) args.push_back(absl::StrCat("--qos=", job.qos));
  for (const std::string& a : job.extra_args) args.push_back(a);
  args.push_back(job.script_path);
  return args;
}

absl::StatusOr<std::string> ParseSbatchJobId(absl::string_view out) {
  const std::string line = Trimmed(out);
  const std::string id = Trimmed(line.substr(0, line.find(';')));
  uint64_t number = 0;
  if (id.empty() || !absl::SimpleAtoi(id, &number)) {
    return absl::InvalidArgumentError(
        absl::StrCat("sbatch printed no job id: \"", line, "\""));
  }
  return id;
}

std::map<std::string, SlurmJobState> ParseJobStates(absl::string_view out) {
  std::map<std::string, SlurmJobState> jobs;
  for (absl::string_view line : absl::StrSplit(out, '\n')) {
    std::vector<std::string> fields = absl::StrSplit(line, '|');
    if (fields.size() < 2) continue;
    const std::string id = Trimmed(fields[0]);
    if (id.empty() || absl::StrContains(id, '.')) continue;
    SlurmJobState s;
    // sacct: "CANCELLED by 1000".
    const std::string state = Trimmed(fields[1]);
    s.state = state.substr(0, state.find(' '));
    if (fields.size() > 2) {
      s.reason = Trimmed(fields[2]);
      if (s.reason == "None" || s.reason == "(null)") s.reason.clear();
    }
    jobs[id] = s;
  }
  return jobs;
}

absl::StatusOr<std::string> SlurmCommands::Submit(const SlurmJobRequest& job) {
  std::vector<std::string> argv = {"sbatch"};
  for (std::string& a : SbatchArguments(job)) argv.push_back(std::move(a));
  ASSIGN_OR_RETURN(CommandOutput o, RunCommand(argv, timeout_));
  if (o.exit_code != 0) {
    const std::string why = absl::StrCat("sbatch: ", Said(o));
    return ControllerDown(o) ? absl::UnavailableError(why)
                             : absl::InvalidArgumentError(why);
  }
  return ParseSbatchJobId(o.out);
}

absl::StatusOr<std::map<std::string, SlurmJobState>> SlurmCommands::Query(
    const std::vector<std::string>& job_ids) {
  std::map<std::string, SlurmJobState> jobs;
  if (job_ids.empty()) return jobs;
  const std::string list = absl::StrJoin(job_ids, ",");
  ASSIGN_OR_RETURN(
      CommandOutput q,
      RunCommand({"squeue", "--noheader", "--states=all",
                  absl::StrCat("--jobs=", list), "--format=%i|%T|%r"},
                 timeout_));
  // squeue fails when it knows none of the jobs ("Invalid job id").
  if (q.exit_code != 0 && !absl::StrContains(q.err, "Invalid job id")) {
    return absl::UnavailableError(absl::StrCat("squeue: ", Said(q)));
  }
  if (q.exit_code == 0) jobs = ParseJobStates(q.out);
  std::vector<std::string> forgotten;
  for (const std::string& id : job_ids) {
    if (jobs.count(id) == 0) forgotten.push_back(id);
  }
  if (forgotten.empty()) return jobs;
  // A cluster without accounting (sacct: "accounting storage is
  // disabled") has forgotten them for good.
  auto a = RunCommand({"sacct", "--noheader", "--parsable2", "--allocations",
                       absl::StrCat("--jobs=", absl::StrJoin(forgotten, ",")),
                       "--format=JobID,State,Reason"},
                      timeout_);
  if (a.ok() && a->exit_code == 0) {
    for (auto& [id, state] : ParseJobStates(a->out)) jobs[id] = state;
  }
  return jobs;
}

absl::Status SlurmCommands::Cancel(const std::string& job_id) {
  ASSIGN_OR_RETURN(CommandOutput o, RunCommand({"scancel", job_id}, timeout_));
  // scancel of a job that has already ended is not an error here.
  if (o.exit_code != 0 &&
      !absl::StrContains(o.err, "already completing or completed") &&
      !absl::StrContains(o.err, "Invalid job id")) {
    return absl::UnavailableError(absl::StrCat("scancel: ", Said(o)));
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::server
