#ifndef DYNDERIV_SERVER_CASE_SCHEDULER_H_
#define DYNDERIV_SERVER_CASE_SCHEDULER_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "server/case_executor.h"
#include "server/case_queue.h"
#include "server/case_store.h"
#include "server/case_validation.h"
#include "server/event_hub.h"
#include "server/prepared_cases.h"
#include "server/validation_pool.h"

namespace dynderiv::server {

struct SubmitRequest {
  v1::CaseSpec spec;
  std::string request_id;
  int priority = 0;
  bool force = false;
  std::string owner;
};

// Who asks: the token's name and whether it may act on others' cases.
struct Requester {
  std::string name;
  bool admin = false;
};

struct SchedulerOptions {
  CaseLimits limits;
  // Threads that build the grids of new submissions, and how many
  // submissions may wait for one before the next is refused
  // (RESOURCE_EXHAUSTED, retry later).
  int validation_threads = 2;
  int max_validating = 1024;
};

// The life of cases between the service and the workers: admission
// (validation, idempotency, the queue bound), cancellation, recovery after
// a restart and the drain before a stop.
//
// Admission runs in two parts. On the caller's thread (gRPC's callback
// thread): the cheap checks of the whole spec and the idempotency lookup,
// so a repeat is answered at once. Then, for a new case only, the grid is
// built on a validation thread; a grid that cannot be built is refused
// naming its field, and the built one is handed to the worker that will
// run the case (PreparedCases).
class CaseScheduler {
 public:
  CaseScheduler(CaseStore& cases, CaseQueue& queue, CaseExecutor& executor,
                EventHub& hub, PreparedCases& prepared,
                const SchedulerOptions& options)
      : cases_(cases),
        queue_(queue),
        executor_(executor),
        hub_(hub),
        prepared_(prepared),
        limits_(options.limits),
        validation_(options.validation_threads, options.max_validating) {}

  // Cases left RUNNING by a daemon that died go back to QUEUED (their
  // checkpoint lets them continue) unless the executor still follows them
  // (a cluster job), and every QUEUED case is queued again in priority and
  // submission order. Call before the executor starts.
  absl::Status Recover();

  using SubmitDone = std::function<void(absl::StatusOr<SubmitOutcome>)>;
  // Calls `done` exactly once, on this thread (errors of the cheap checks,
  // repeats) or on a validation thread (new cases): INVALID_ARGUMENT (bad
  // spec, priority, request_id), RESOURCE_EXHAUSTED (queue full, case too
  // large, too many submissions being validated), UNAVAILABLE (draining).
  void SubmitAsync(const SubmitRequest& request, SubmitDone done);

  // A queued case is cancelled at once; a running one stops at its next
  // physical step (the returned case may still say RUNNING; WatchCase
  // shows the end). PERMISSION_DENIED for another owner's case unless
  // admin; FAILED_PRECONDITION once finished.
  absl::StatusOr<v1::Case> Cancel(int64_t id, const Requester& who);

  // Refuses new submissions from now on and waits for the ones being
  // validated to be answered.
  void StartDrain() {
    draining_ = true;
    validation_.Close();
  }
  bool draining() const { return draining_; }

 private:
  CaseStore& cases_;
  CaseQueue& queue_;
  CaseExecutor& executor_;
  // The grid-building part of admission, on a validation thread.
  absl::StatusOr<SubmitOutcome> Admit(const SubmitRequest& request,
                                      spec::ResolvedCase checked,
                                      const std::string& spec_hash);

  EventHub& hub_;
  PreparedCases& prepared_;
  const CaseLimits limits_;
  // Holds the queue-bound check and the insert together.
  std::mutex admit_mu_;
  std::atomic<bool> draining_{false};
  // Last: its threads use the members above until it is closed.
  ValidationPool validation_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_SCHEDULER_H_
