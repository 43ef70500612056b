#include "server/worker_pool.h"

#include <google/protobuf/util/time_util.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "server/derivative_proto.h"
#include "server/server_log.h"
#include "server/store_recorder.h"
#include "solver/run/case_run.h"
#include "solver/run/checkpoint.h"
#include "solver/spec/canonical_spec.h"
#include "solver/spec/resolved_case.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

// Whether a failed store write may succeed later: space freed, the
// filesystem writable again, a lock released. A refused transition (the
// case gone, or in another state) will not.
bool StoreMayRecover(const absl::Status& s) {
  return absl::IsResourceExhausted(s) || absl::IsInternal(s) ||
         absl::IsUnavailable(s);
}

namespace fs = std::filesystem;

bool IsUnsteady(spec::MotionKind kind) {
  return kind != spec::MotionKind::kSteady && kind != spec::MotionKind::kRotary;
}

// The stored history of a resumed run is the checkpoint's: every step up
// to it, exactly as computed (a crash may have come between the checkpoint
// and the store's copy of its last steps), and nothing after it.
absl::Status RestoreHistory(int64_t id, const run::CheckpointState& cp,
                            HistoryStore& history) {
  RETURN_IF_ERROR(history.Truncate(id, -1));
  std::vector<run::StepSample> samples(cp.time.size());
  for (size_t n = 0; n < cp.time.size(); ++n) {
    samples[n].step = static_cast<int>(n);
    samples[n].t = cp.time[n];
    for (size_t c = 0; c < cp.channel_names.size(); ++c) {
      samples[n].channels[cp.channel_names[c]] = cp.channels[c][n];
    }
  }
  return history.Append(id, samples);
}

}  // namespace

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
  StoreRecorder recorder(id, cases_, history_, hub_, running->token);
  const fs::path dir = fs::path(options_.data_dir) / "cases" / name;
  const fs::path checkpoint = dir / "checkpoint.bin";

  auto execute = [&]() -> absl::StatusOr<v1::GetDerivativesResponse> {
    // The grid built at submission, when this is the case it was built
    // for; otherwise (after a restart, or dropped from the bounded cache)
    // the stored spec is resolved and its grid built here.
    std::shared_ptr<spec::ResolvedCase> resolved = prepared_.Take(
        id, spec::CanonicalFingerprint(spec::CanonicalBytes(spec)));
    if (resolved == nullptr) {
      spec::ResolveOptions resolve;
      resolve.grid_limits.max_cells = options_.limits.max_cells;
      ASSIGN_OR_RETURN(auto built, spec::ResolveCase(spec, resolve));
      resolved = std::make_shared<spec::ResolvedCase>(std::move(built));
    } else {
      LogInfo(name, ": using the grid built at submission");
    }
    const spec::RunPlan* plan = &resolved->plan;
    spec::FlowSetup* setup = &resolved->flow;
    if (setup->threads == 0) setup->threads = options_.threads_per_case;
    setup->threads = std::min(setup->threads, options_.max_threads_per_case);
    run::RunControls controls;
    controls.cancel = &running->token;
    controls.observers.push_back(&recorder);
    controls.spec_fingerprint = resolved->fingerprint;
    if (IsUnsteady(plan->kind)) {
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) {
        return absl::InternalError(
            absl::StrCat("cannot create ", dir.string(), ": ", ec.message()));
      }
      controls.checkpoint_path = checkpoint.string();
      auto cp = run::ReadCheckpoint(controls.checkpoint_path);
      if (cp.ok() && cp->spec_fingerprint == controls.spec_fingerprint) {
        controls.resume = true;
        RETURN_IF_ERROR(RestoreHistory(id, *cp, history_));
        recorder.Message(
            absl::StrCat("resuming from the checkpoint at step ", cp->step));
        LogInfo(name, ": resuming from the checkpoint at step ", cp->step);
      } else if (!absl::IsNotFound(cp.status())) {
        LogWarning(name, ": ignoring the checkpoint (",
                   cp.ok() ? "another spec" : cp.status().ToString(),
                   "); starting over");
      }
    }
    if (!controls.resume) {
      RETURN_IF_ERROR(history_.Truncate(id, -1));
      RETURN_IF_ERROR(history_.ClearResiduals(id));
    }
    LogInfo(name, ": running \"", spec.name(), "\" (",
            spec::MotionKindName(plan->kind), ", ",
            setup->grid.grid.CellCount(), " cells, ", setup->threads,
            " threads)");
    // The reference values and provenance of every derivative this case
    // reports, per cycle (events) and at the end (the store).
    DerivativeContext context;
    context.reference_length = setup->reference_length;
    context.reference_area = setup->reference_area;
    context.moment_center.set_x(spec.reference().moment_center().x());
    context.moment_center.set_y(spec.reference().moment_center().y());
    context.moment_center.set_z(spec.reference().moment_center().z());
    context.provenance.set_case_id(name);
    context.provenance.set_spec_hash(c->spec_hash());
    context.provenance.set_solver_version(options_.solver_version);
    context.provenance.set_grid_cells(setup->grid.grid.CellCount());
    recorder.SetDerivativeContext(context);
    auto result = run::RunCase(*setup, *plan, controls);
    RETURN_IF_ERROR(recorder.Finish());
    if (!result.ok()) return result.status();
    if (result->cancelled) return absl::CancelledError("");
    *context.provenance.mutable_time() =
        google::protobuf::util::TimeUtil::GetCurrentTime();
    context.provenance.set_solves(result->solves);
    context.provenance.set_unconverged_solves(result->unconverged_solves);
    context.provenance.set_quality(run::IterationsConverged(*result)
                                       ? v1::ITERATIONS_CONVERGED
                                       : v1::ITERATIONS_UNCONVERGED);
    return DerivativesResponse(result->identification, resolved->estimates,
                               result->warnings, context);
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
  // The outcome must land, or the store would show the case RUNNING with
  // no worker until the next start. A full disk (or a read-only store)
  // that failed the run fails this write too: try again until there is
  // room. A drain stops trying; the next start requeues the case.
  absl::StatusOr<v1::CaseEvent> event = record();
  for (auto wait = std::chrono::milliseconds(500);
       !event.ok() && StoreMayRecover(event.status()) && !Draining();
       wait = std::min(2 * wait, std::chrono::milliseconds(10000))) {
    LogError(name, ": cannot record the outcome (", event.status(),
             "); trying again in ", wait.count(), " ms");
    std::this_thread::sleep_for(wait);
    event = record();
  }
  if (!event.ok()) {
    LogError(name, ": cannot record the outcome: ", event.status(),
             "; the next start requeues it");
  }
  if (finished) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  forget();
  hub_.Notify(id);
}

}  // namespace dynderiv::server
