#ifndef DYNDERIV_SERVER_WORKER_POOL_H_
#define DYNDERIV_SERVER_WORKER_POOL_H_

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/case_executor.h"
#include "server/case_queue.h"
#include "server/case_store.h"
#include "server/case_validation.h"
#include "server/event_hub.h"
#include "server/history_store.h"
#include "server/prepared_cases.h"
#include "solver/run/cancel_token.h"

namespace dynderiv::server {

// Solver threads one case may use so that `workers` cases at once never
// run more threads than `cores`: at least 1, at most cores / workers. The
// solver's results do not depend on the thread count, so the cap changes
// only the speed, and more threads than cores make a run many times slower
// on a shared machine (the sweeps wait at their barriers).
// REQUIRES: requested >= 1, workers >= 1.
int SolverThreadsPerCase(int requested, int workers, int cores);

// The cores this process may run on (its CPU affinity), at least 1.
int AvailableCores();

struct WorkerOptions {
  int workers = 1;
  // OpenMP threads of one case unless its numerics.threads says otherwise;
  // either is capped at max_threads_per_case.
  int threads_per_case = 1;
  int max_threads_per_case = 1;
  // Checkpoints live in data_dir/cases/<id>/.
  std::string data_dir;
  CaseLimits limits;
  std::string solver_version;
};

// The local executor: N threads, each taking the next case from the queue
// and running it with a RunRecorder into the store watching. A case that has a
// checkpoint continues from it (after a crash or a drain); the samples the
// store holds past the checkpoint are replaced by the recomputed ones.
class WorkerPool : public CaseExecutor {
 public:
  // A case whose grid was built at submission takes it from `prepared`.
  WorkerPool(CaseQueue& queue, CaseStore& cases, HistoryStore& history,
             EventHub& hub, PreparedCases& prepared, WorkerOptions options);
  ~WorkerPool() override;

  // Nothing outlives the daemon here: a stale case resumes from its
  // checkpoint through the queue.
  bool Adopt(int64_t /*id*/) override { return false; }
  void Start() override;
  // Stops a running case at its next step; it ends CANCELLED with
  // `reason`. False when the case is not running here.
  bool Cancel(int64_t id, const std::string& reason) override;
  // Stops every running case at its next step with a checkpoint and
  // returns it to QUEUED; closes the queue. Join() waits for the workers.
  void Drain() override;
  void Join() override;
  size_t running() const override;

 private:
  struct Running {
    run::CancelToken token;
    std::string reason;
    bool drain = false;
  };
  void Work();
  void RunOne(int64_t id);
  bool Draining() const;

  CaseQueue& queue_;
  CaseStore& cases_;
  HistoryStore& history_;
  EventHub& hub_;
  PreparedCases& prepared_;
  const WorkerOptions options_;
  mutable std::mutex mu_;
  std::map<int64_t, std::shared_ptr<Running>> running_;
  bool draining_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_WORKER_POOL_H_
