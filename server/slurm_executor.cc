#include "server/slurm_executor.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "server/case_execution.h"
#include "server/case_id.h"
#include "server/case_outcome.h"
#include "server/run_record.h"
#include "server/server_log.h"
#include "server/store_record_sink.h"
#include "server/stored_history.h"
#include "server/token_digest.h"
#include "solver/spec/canonical_spec.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

// A single-quoted shell word.
std::string ShellWord(absl::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

// Job names say what they are: "dynderiv-c-000012-ansr-5-cal-pitch".
std::string JobName(const std::string& case_name, const std::string& title) {
  std::string slug;
  for (char c : title) {
    if (absl::ascii_isalnum(static_cast<unsigned char>(c))) {
      slug += absl::ascii_tolower(static_cast<unsigned char>(c));
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  std::string name = absl::StrCat("dynderiv-", case_name);
  if (!slug.empty()) absl::StrAppend(&name, "-", slug);
  return name.substr(0, 64);
}

// Written to a temporary name and renamed, with `mode`, so a node never
// reads half a file.
absl::Status WriteFileAtomically(const fs::path& path, const std::string& text,
                                 mode_t mode) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      return absl::InternalError(absl::StrCat("cannot write ", tmp.string()));
    }
  }
  if (chmod(tmp.c_str(), mode) != 0 || rename(tmp.c_str(), path.c_str()) != 0) {
    return absl::InternalError(absl::StrCat("cannot write ", path.string()));
  }
  return absl::OkStatus();
}

RunRecordBatch BatchFromReport(const v1::ReportRequest& r) {
  RunRecordBatch batch;
  for (const v1::WorkerSample& s : r.samples()) {
    run::StepSample sample;
    sample.step = static_cast<int>(s.step());
    sample.t = s.t();
    sample.channels.insert(s.channels().begin(), s.channels().end());
    batch.samples.push_back(std::move(sample));
  }
  for (const v1::WorkerResidual& x : r.residuals()) {
    batch.residuals.emplace_back(static_cast<int>(x.iteration()), x.residual());
  }
  batch.events.assign(r.events().begin(), r.events().end());
  return batch;
}

}  // namespace

SlurmExecutor::SlurmExecutor(CaseQueue& queue, CaseStore& cases,
                             HistoryStore& history, ClusterJobStore& jobs,
                             EventHub& hub, PreparedCases& prepared,
                             SlurmClient& slurm, SlurmOptions options)
    : queue_(queue),
      cases_(cases),
      history_(history),
      jobs_(jobs),
      hub_(hub),
      prepared_(prepared),
      slurm_(slurm),
      options_(std::move(options)) {}

SlurmExecutor::~SlurmExecutor() {
  Drain();
  Join();
}

std::string SlurmExecutor::CaseDir(int64_t id) const {
  return (fs::path(options_.data_dir) / "cases" / FormatCaseId(id)).string();
}

bool SlurmExecutor::Stopping() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stopping_;
}

void SlurmExecutor::Notice(int64_t id, const std::string& text) {
  LogInfo(FormatCaseId(id), ": ", text);
  v1::CaseEvent event;
  event.set_message(text);
  if (cases_.Append(id, std::move(event)).ok()) hub_.Notify(id);
}

bool SlurmExecutor::Adopt(int64_t id) {
  auto job = jobs_.Get(id);
  if (!job.ok() || !job->has_value()) return false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    followed_[id].job = **job;
  }
  Notice(id, absl::StrCat("the daemon restarted; following Slurm job ",
                          (*job)->job_id, " again"));
  return true;
}

void SlurmExecutor::Start() {
  dispatcher_ = std::thread([this] { Dispatch(); });
  monitor_ = std::thread([this] { Monitor(); });
}

void SlurmExecutor::Drain() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  changed_.notify_all();
  queue_.Close();
}

void SlurmExecutor::Join() {
  if (dispatcher_.joinable()) dispatcher_.join();
  if (monitor_.joinable()) monitor_.join();
}

size_t SlurmExecutor::running() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<size_t>(
      std::count_if(followed_.begin(), followed_.end(),
                    [](const auto& f) { return !f.second.ended; }));
}

void SlurmExecutor::Dispatch() {
  while (auto id = queue_.Pop()) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      changed_.wait(lock, [&] {
        if (stopping_) return true;
        size_t active = 0;
        for (const auto& [_, f] : followed_) active += f.ended ? 0 : 1;
        return active < static_cast<size_t>(options_.max_jobs);
      });
      // Popped, not started: it stays QUEUED for the next start.
      if (stopping_) return;
    }
    auto started = cases_.StartIfQueued(*id);
    if (!started.ok()) {
      LogError(FormatCaseId(*id), ": cannot start: ", started.status());
    }
    if (!started.ok() || !*started) continue;
    hub_.Notify(*id);
    SubmitJob(*id, 1, "");
  }
}

void SlurmExecutor::SubmitJob(int64_t id, int attempt, const std::string& why) {
  const std::string name = FormatCaseId(id);
  auto fail = [&](const std::string& error) {
    LogWarning(name, ": failed: ", error);
    EndCase(id, v1::FAILED, error);
    Forget(id, false);
  };
  auto c = cases_.Get(id);
  if (!c.ok()) {
    LogError(name, ": cannot read the case: ", c.status());
    return;
  }
  // The time limit needs the case's size: the grid built at submission,
  // or built here.
  std::shared_ptr<spec::ResolvedCase> resolved = prepared_.Take(
      id, spec::CanonicalFingerprint(spec::CanonicalBytes(c->spec())));
  if (resolved == nullptr) {
    spec::ResolveOptions resolve;
    resolve.grid_limits.max_cells = options_.limits.max_cells;
    resolve.files.uploaded_dir = options_.limits.uploaded_grid_dir;
    auto built = spec::ResolveCase(c->spec(), resolve);
    if (!built.ok()) return fail(std::string(built.status().message()));
    resolved = std::make_shared<spec::ResolvedCase>(*std::move(built));
  }
  const int cpus = resolved->flow.threads > 0 ? resolved->flow.threads
                                              : options_.cpus_per_task;
  const std::string token = NewSecretToken();
  if (token.empty()) return fail("cannot generate a worker token (OpenSSL)");
  const fs::path dir = CaseDir(id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    return fail(
        absl::StrCat("cannot create ", dir.string(), ": ", ec.message()));
  }
  const fs::path token_file = dir / "worker_token";
  const fs::path script = dir / "job.sh";
  std::string text = absl::StrCat(
      "#!/bin/sh\n# Written by dynderivd for case ", name, ", attempt ",
      attempt, " (docs/slurm.md).\nexec ", ShellWord(options_.worker_command),
      " worker --daemon ", ShellWord(options_.worker_address), " --case ", name,
      " --token-file ", ShellWord(token_file.string()),
      options_.worker_tls_ca.empty()
          ? std::string()
          : absl::StrCat(" --tls-ca ", ShellWord(options_.worker_tls_ca)),
      " --report-grace ", options_.report_grace.count(), "\n");
  absl::Status written = WriteFileAtomically(token_file, token + "\n", 0600);
  if (written.ok()) written = WriteFileAtomically(script, text, 0700);
  if (!written.ok()) return fail(std::string(written.message()));

  SlurmJobRequest request;
  request.name = JobName(name, c->spec().name());
  request.script_path = script.string();
  request.output_path = (dir / "slurm-%j.out").string();
  request.work_dir = dir.string();
  request.cpus = cpus;
  request.time_limit_minutes = JobTimeLimitMinutes(MaxCellIterations(*resolved),
                                                   cpus, options_.time_limit);
  request.partition = options_.partition;
  request.account = options_.account;
  request.qos = options_.qos;
  request.extra_args = options_.extra_sbatch_args;

  absl::StatusOr<std::string> job_id = slurm_.Submit(request);
  bool told = false;
  for (auto wait = std::chrono::seconds(2);
       !job_id.ok() && absl::IsUnavailable(job_id.status());
       wait = std::min(2 * wait, std::chrono::seconds(60))) {
    if (!told) {
      Notice(id, absl::StrCat("the Slurm controller cannot be reached (",
                              job_id.status().message(), "); trying again"));
      told = true;
    }
    std::unique_lock<std::mutex> lock(mu_);
    if (changed_.wait_for(lock, wait, [&] { return stopping_; })) {
      lock.unlock();
      // No job: the next start queues it again.
      cases_.Transition(id, v1::QUEUED).IgnoreError();
      return;
    }
    lock.unlock();
    job_id = slurm_.Submit(request);
  }
  if (!job_id.ok()) return fail(std::string(job_id.status().message()));

  ClusterJob job;
  job.case_id = id;
  job.job_id = *job_id;
  job.attempt = attempt;
  job.token_digest = TokenDigest(token);
  absl::Status put = jobs_.Put(job);
  if (!put.ok()) {
    slurm_.Cancel(*job_id).IgnoreError();
    return fail(
        absl::StrCat("cannot record Slurm job ", *job_id, ": ", put.message()));
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    Followed& f = followed_[id];
    f = Followed();
    f.job = job;
  }
  Notice(id,
         absl::StrCat("submitted to Slurm as job ", *job_id, " (", request.name,
                      ", ", cpus, cpus == 1 ? " CPU" : " CPUs", ", time limit ",
                      request.time_limit_minutes, " min",
                      options_.partition.empty()
                          ? std::string()
                          : absl::StrCat(", partition ", options_.partition),
                      "), attempt ", attempt, " of ", 1 + options_.retry_limit,
                      why));
}

void SlurmExecutor::Monitor() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      if (changed_.wait_for(lock, options_.poll_interval,
                            [&] { return stopping_; })) {
        return;
      }
    }
    Poll();
  }
}

void SlurmExecutor::PollNow() { Poll(); }

void SlurmExecutor::Poll() {
  std::map<std::string, int64_t> cases_by_job;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& [id, f] : followed_) cases_by_job[f.job.job_id] = id;
  }
  if (cases_by_job.empty()) return;
  std::vector<std::string> ids;
  for (const auto& [job, _] : cases_by_job) ids.push_back(job);
  auto states = slurm_.Query(ids);
  if (!states.ok()) {
    LogWarning("cannot ask Slurm about ", ids.size(),
               " jobs: ", states.status(), "; asking again in ",
               options_.poll_interval.count(), " ms");
    return;
  }
  for (const auto& [job, id] : cases_by_job) {
    auto it = states->find(job);
    if (it == states->end()) {
      JobEnded(id, {"UNKNOWN", "Slurm no longer knows the job"});
    } else if (IsEndedSlurmState(it->second.state)) {
      JobEnded(id, it->second);
    }
  }
}

void SlurmExecutor::JobEnded(int64_t id, const SlurmJobState& state) {
  const std::string name = FormatCaseId(id);
  ClusterJob job;
  bool ended = false;
  bool succeeded = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = followed_.find(id);
    if (it == followed_.end()) return;
    job = it->second.job;
    ended = it->second.ended;
    succeeded = it->second.succeeded;
  }
  // With its outcome in the store, the job's files go with a case that
  // succeeded or was cancelled, and stay beside a failure.
  auto c = cases_.Get(id);
  if (ended || !c.ok() || c->state() != v1::RUNNING) {
    Forget(id, succeeded || (c.ok() && c->state() == v1::CANCELLED));
    return;
  }
  const std::string what = absl::StrCat(
      "Slurm job ", job.job_id, " ended ", state.state,
      state.reason.empty() ? std::string()
                           : absl::StrCat(" (", state.reason, ")"));
  const std::string output =
      (fs::path(CaseDir(id)) / absl::StrCat("slurm-", job.job_id, ".out"))
          .string();
  if (state.state == "CANCELLED" && !options_.requeue_on_external_cancel) {
    const std::string reason =
        absl::StrCat(what, ": cancelled outside dynderivd (scancel)");
    LogInfo(name, ": ", reason);
    EndCase(id, v1::CANCELLED, reason);
    Forget(id, true);
    return;
  }
  if (job.attempt <= options_.retry_limit) {
    const std::string from = job.interrupted_at_step >= 0
                                 ? absl::StrCat(" from its checkpoint at step ",
                                                job.interrupted_at_step)
                                 : std::string(" from its last checkpoint");
    SubmitJob(id, job.attempt + 1, absl::StrCat(", after ", what, from));
    return;
  }
  const std::string error = absl::StrCat(what, " on attempt ", job.attempt,
                                         " of ", 1 + options_.retry_limit,
                                         "; no retries left (the job's "
                                         "output: ",
                                         output, ")");
  LogWarning(name, ": failed: ", error);
  EndCase(id, v1::FAILED, error);
  Forget(id, false);
}

void SlurmExecutor::EndCase(int64_t id, v1::CaseState state,
                            const std::string& why) {
  RecordOutcome(
      FormatCaseId(id), [&] { return cases_.Transition(id, state, why); },
      [this] { return Stopping(); })
      .IgnoreError();
  jobs_.Remove(id).IgnoreError();
}

void SlurmExecutor::Forget(int64_t id, bool remove_files) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    followed_.erase(id);
  }
  changed_.notify_all();
  hub_.Notify(id);
  if (remove_files) {
    std::error_code ec;
    fs::remove_all(CaseDir(id), ec);
  }
}

bool SlurmExecutor::Cancel(int64_t id, const std::string& reason) {
  std::string job_id;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = followed_.find(id);
    if (it == followed_.end() || it->second.ended) return false;
    it->second.ended = true;
    job_id = it->second.job.job_id;
  }
  const std::string name = FormatCaseId(id);
  absl::Status cancelled = slurm_.Cancel(job_id);
  if (!cancelled.ok()) {
    LogWarning(name, ": scancel ", job_id, ": ", cancelled,
               "; its worker is refused from now on");
  }
  LogInfo(name, ": cancelled (", reason, "); Slurm job ", job_id, " cancelled");
  EndCase(id, v1::CANCELLED, reason);
  hub_.Notify(id);
  return true;
}

absl::Status SlurmExecutor::Authenticate(int64_t id, const std::string& token,
                                         const std::string& call) {
  const std::string name = FormatCaseId(id);
  auto refuse = [&](absl::Status s) {
    LogWarning("worker refused: ", call, " for ", name, ": ", s.message());
    return s;
  };
  if (token.empty()) {
    return refuse(absl::UnauthenticatedError(
        "a worker call needs its job's token: \"authorization: Bearer "
        "<token>\""));
  }
  const std::string digest = TokenDigest(token);
  std::lock_guard<std::mutex> lock(mu_);
  int64_t owner = 0;
  for (const auto& [case_id, f] : followed_) {
    if (SameDigest(f.job.token_digest, digest)) owner = case_id;
  }
  if (owner == 0) {
    return refuse(absl::UnauthenticatedError(
        "the worker token is not that of a job the daemon follows"));
  }
  if (owner != id) {
    return refuse(absl::PermissionDeniedError(absl::StrCat(
        "the worker token is for case ", FormatCaseId(owner), ", not ", name)));
  }
  if (followed_.at(id).ended) {
    return refuse(absl::FailedPreconditionError(absl::StrCat(
        "case ", name, " no longer runs (it ended, or was cancelled)")));
  }
  return absl::OkStatus();
}

absl::StatusOr<v1::StartRunResponse> SlurmExecutor::StartRun(
    int64_t id, const std::string& token, const v1::StartRunRequest& r) {
  RETURN_IF_ERROR(Authenticate(id, token, "StartRun"));
  ASSIGN_OR_RETURN(v1::Case c, cases_.Get(id));
  v1::StartRunResponse response;
  response.set_checkpoint_path(
      (fs::path(CaseDir(id)) / "checkpoint.bin").string());
  std::string notice;
  ASSIGN_OR_RETURN(bool resume,
                   PrepareStoredHistory(id, response.checkpoint_path(),
                                        c.spec(), history_, &notice));
  Notice(id, absl::StrCat(
                 "running on ", r.host().empty() ? "?" : r.host(),
                 " as Slurm job ", r.job_id(),
                 notice.empty() ? std::string() : absl::StrCat("; ", notice)));
  *response.mutable_spec() = c.spec();
  response.set_spec_hash(c.spec_hash());
  const int threads = c.spec().numerics().threads() > 0
                          ? static_cast<int>(c.spec().numerics().threads())
                          : options_.cpus_per_task;
  response.set_threads(static_cast<uint32_t>(threads));
  response.set_resume(resume);
  response.set_solver_version(options_.solver_version);
  response.set_max_cells(options_.limits.max_cells);
  response.set_uploaded_grid_dir(options_.limits.uploaded_grid_dir);
  return response;
}

absl::Status SlurmExecutor::Report(int64_t id, const std::string& token,
                                   const v1::ReportRequest& r) {
  RETURN_IF_ERROR(Authenticate(id, token, "Report"));
  for (const v1::CaseEvent& e : r.events()) {
    if (e.event_case() == v1::CaseEvent::kState) {
      return absl::InvalidArgumentError(
          "events[].state: a worker reports no state changes; FinishRun "
          "ends the run");
    }
  }
  // One report at a time (the store takes one writer anyway), so a batch
  // sent again while its first copy is still being written is applied
  // once.
  std::lock_guard<std::mutex> reporting(report_mu_);
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = followed_.find(id);
    if (it == followed_.end()) {
      return absl::FailedPreconditionError("the case no longer runs");
    }
    if (r.sequence() <= it->second.job.report_sequence) {
      return absl::OkStatus();
    }
  }
  StoreRecordSink sink(id, cases_, history_, hub_);
  RETURN_IF_ERROR(sink.Replace(BatchFromReport(r)));
  RETURN_IF_ERROR(jobs_.SetReportSequence(id, r.sequence()));
  std::lock_guard<std::mutex> lock(mu_);
  auto it = followed_.find(id);
  if (it != followed_.end()) it->second.job.report_sequence = r.sequence();
  return absl::OkStatus();
}

absl::Status SlurmExecutor::FinishRun(int64_t id, const std::string& token,
                                      const v1::FinishRunRequest& r) {
  RETURN_IF_ERROR(Authenticate(id, token, "FinishRun"));
  const std::string name = FormatCaseId(id);
  if (r.outcome_case() == v1::FinishRunRequest::kInterruptedAtStep) {
    RETURN_IF_ERROR(jobs_.SetInterrupted(id, r.interrupted_at_step()));
    {
      std::lock_guard<std::mutex> lock(mu_);
      auto it = followed_.find(id);
      if (it != followed_.end()) {
        it->second.job.interrupted_at_step = r.interrupted_at_step();
      }
    }
    Notice(id, absl::StrCat("the worker was stopped by a signal (the time "
                            "limit, preemption or scancel) with a checkpoint "
                            "at step ",
                            r.interrupted_at_step()));
    return absl::OkStatus();
  }
  std::function<absl::StatusOr<v1::CaseEvent>()> record;
  bool succeeded = false;
  if (r.outcome_case() == v1::FinishRunRequest::kDerivatives) {
    record = [&] { return cases_.Succeed(id, r.derivatives()); };
    succeeded = true;
    LogInfo(name, ": succeeded");
  } else if (r.outcome_case() == v1::FinishRunRequest::kFailure) {
    record = [&] { return cases_.Transition(id, v1::FAILED, r.failure()); };
    LogWarning(name, ": failed: ", r.failure());
  } else {
    return absl::InvalidArgumentError(
        "outcome: one of derivatives, failure or interrupted_at_step");
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = followed_.find(id);
    if (it == followed_.end() || it->second.ended) {
      return absl::FailedPreconditionError(
          absl::StrCat("case ", name, " no longer runs"));
    }
    it->second.ended = true;
    it->second.succeeded = succeeded;
  }
  RETURN_IF_ERROR(RecordOutcome(name, record, [this] { return Stopping(); }));
  jobs_.Remove(id).IgnoreError();
  hub_.Notify(id);
  changed_.notify_all();
  return absl::OkStatus();
}

}  // namespace dynderiv::server
