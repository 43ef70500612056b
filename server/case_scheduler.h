#ifndef DYNDERIV_SERVER_CASE_SCHEDULER_H_
#define DYNDERIV_SERVER_CASE_SCHEDULER_H_

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "server/case_queue.h"
#include "server/case_store.h"
#include "server/case_validation.h"
#include "server/event_hub.h"
#include "server/worker_pool.h"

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

// The life of cases between the service and the workers: admission
// (validation, idempotency, the queue bound), cancellation, recovery after
// a restart and the drain before a stop.
class CaseScheduler {
 public:
  CaseScheduler(CaseStore& cases, CaseQueue& queue, WorkerPool& workers,
                EventHub& hub, CaseLimits limits)
      : cases_(cases),
        queue_(queue),
        workers_(workers),
        hub_(hub),
        limits_(limits) {}

  // Cases left RUNNING by a daemon that died go back to QUEUED (their
  // checkpoint lets them continue), and every QUEUED case is queued again
  // in priority and submission order. Call before the workers start.
  absl::Status Recover();

  // INVALID_ARGUMENT (bad spec, priority, request_id), RESOURCE_EXHAUSTED
  // (queue full, case too large), UNAVAILABLE (draining).
  absl::StatusOr<SubmitOutcome> Submit(const SubmitRequest& request);

  // A queued case is cancelled at once; a running one stops at its next
  // physical step (the returned case may still say RUNNING; WatchCase
  // shows the end). PERMISSION_DENIED for another owner's case unless
  // admin; FAILED_PRECONDITION once finished.
  absl::StatusOr<v1::Case> Cancel(int64_t id, const Requester& who);

  // Refuses new submissions from now on.
  void StartDrain() { draining_ = true; }
  bool draining() const { return draining_; }

 private:
  CaseStore& cases_;
  CaseQueue& queue_;
  WorkerPool& workers_;
  EventHub& hub_;
  const CaseLimits limits_;
  // Holds the queue-bound check and the insert together.
  std::mutex admit_mu_;
  std::atomic<bool> draining_{false};
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_SCHEDULER_H_
