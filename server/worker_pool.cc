#include "server/worker_pool.h"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "absl/strings/str_cat.h"
#include "server/case_execution.h"
#include "server/case_id.h"
#include "server/case_outcome.h"
#include "server/run_record.h"
#include "server/run_recorder.h"
#include "server/server_log.h"
#include "server/store_record_sink.h"
#include "server/stored_history.h"
#include "solver/spec/canonical_spec.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {

namespace fs = std::filesystem;

int SolverThreadsPerCase(int requested, int workers, int cores) {
  return std::max(1, std::min(requested, cores / workers));
}

int AvailableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    return std::max(1, CPU_COUNT(&set));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

WorkerPool::WorkerPool(CaseQueue& queue, CaseStore& cases,
                       HistoryStore& history, EventHub& hub,
                       PreparedCases& prepared, WorkerOptions options)
    : queue_(queue),
      cases_(cases),
      history_(history),
      hub_(hub),
      prepared_(prepared),
      options_(std::move(options)) {}

WorkerPool::~WorkerPool() {
  Drain();
  Join();
}

void WorkerPool::Start() {
  for (int w = 0; w < options_.workers; ++w) {
    threads_.emplace_back([this] { Work(); });
  }
}

bool WorkerPool::Cancel(int64_t id, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = running_.find(id);
  if (it == running_.end()) return false;
  it->second->reason = reason;
  it->second->token.Cancel();
  return true;
}

void WorkerPool::Drain() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    draining_ = true;
    for (auto& [id, r] : running_) {
      r->drain = true;
      r->token.Cancel();
    }
  }
  queue_.Close();
}

void WorkerPool::Join() {
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

size_t WorkerPool::running() const {
  std::lock_guard<std::mutex> lock(mu_);
  return running_.size();
}

bool WorkerPool::Draining() const {
  std::lock_guard<std::mutex> lock(mu_);
  return draining_;
}

void WorkerPool::Work() {
  while (auto id = queue_.Pop()) RunOne(*id);
}

void WorkerPool::RunOne(int64_t id) {
  const std::string name = FormatCaseId(id);
  auto running = std::make_shared<Running>();
  {
    std::lock_guard<std::mutex> lock(mu_);
    // Popped just before a drain closed the queue: it stays QUEUED.
    if (draining_) return;
    running_[id] = running;
  }
  auto forget = [&] {
    std::lock_guard<std::mutex> lock(mu_);
    running_.erase(id);
  };
  auto started = cases_.StartIfQueued(id);
  if (!started.ok() || !*started) {
    if (!started.ok()) LogError(name, ": cannot start: ", started.status());
    forget();
    return;
  }
  hub_.Notify(id);
  auto c = cases_.Get(id);
  if (!c.ok()) {
    LogError(name, ": cannot read the case: ", c.status());
    forget();
    return;
  }
  const v1::CaseSpec& spec = c->spec();
  StoreRecordSink sink(id, cases_, history_, hub_);
  RunRecorder recorder(sink, running->token);
  const fs::path dir = fs::path(options_.data_dir) / "cases" / name;

  auto execute = [&]() -> absl::StatusOr<v1::GetDerivativesResponse> {
    CaseExecution e;
    e.case_id = id;
    e.spec = spec;
    e.spec_hash = c->spec_hash();
    e.solver_version = options_.solver_version;
    e.threads = options_.threads_per_case;
    e.max_threads = options_.max_threads_per_case;
    e.max_cells = options_.limits.max_cells;
    e.uploaded_grid_dir = options_.limits.uploaded_grid_dir;
    e.checkpoint_path = (dir / "checkpoint.bin").string();
    // The grid built at submission, when this is the case it was built
    // for; otherwise (after a restart, or dropped from the bounded cache)
    // the stored spec is resolved and its grid built by ExecuteCase.
    e.resolved = prepared_.Take(
        id, spec::CanonicalFingerprint(spec::CanonicalBytes(spec)));
    if (e.resolved != nullptr) {
      LogInfo(name, ": using the grid built at submission");
    }
    std::string notice;
    ASSIGN_OR_RETURN(e.resume, PrepareStoredHistory(id, e.checkpoint_path, spec,
                                                    history_, &notice));
    if (!notice.empty()) {
      if (e.resume) recorder.Message(notice);
      LogInfo(name, ": ", notice);
    }
    return ExecuteCase(e, recorder, running->token);
  };

  auto response = execute();
  bool finished = true;
  std::function<absl::StatusOr<v1::CaseEvent>()> record;
  if (response.ok()) {
    record = [&] { return cases_.Succeed(id, *response); };
    LogInfo(name, ": succeeded");
  } else if (absl::IsCancelled(response.status()) && running->drain) {
    record = [&] { return cases_.Transition(id, v1::QUEUED); };
    finished = false;
    LogInfo(name, ": checkpointed and requeued for the next start");
  } else if (absl::IsCancelled(response.status())) {
    record = [&] {
      return cases_.Transition(id, v1::CANCELLED, running->reason);
    };
    LogInfo(name, ": cancelled (", running->reason, ")");
  } else {
    record = [&] {
      return cases_.Transition(id, v1::FAILED,
                               std::string(response.status().message()));
    };
    LogWarning(name, ": failed: ", response.status());
  }
  RecordOutcome(name, record, [this] { return Draining(); }).IgnoreError();
  if (finished) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  forget();
  hub_.Notify(id);
}

}  // namespace dynderiv::server
