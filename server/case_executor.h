#ifndef DYNDERIV_SERVER_CASE_EXECUTOR_H_
#define DYNDERIV_SERVER_CASE_EXECUTOR_H_

#include <cstddef>
#include <cstdint>
#include <string>

namespace dynderiv::server {

// Where the daemon's queued cases run: its own worker threads (WorkerPool,
// the default) or a cluster's batch jobs (SlurmExecutor). An executor
// takes cases from the queue, moves them to RUNNING and records how each
// ended; the store and the queue stay the daemon's.
class CaseExecutor {
 public:
  virtual ~CaseExecutor() = default;

  // A case the previous daemon left RUNNING: true when this executor still
  // follows it where it runs (a cluster job that outlived the daemon);
  // false sends it back to the queue. Called before Start().
  virtual bool Adopt(int64_t id) = 0;
  virtual void Start() = 0;
  // Stops a running case; it ends CANCELLED with `reason`. False when the
  // case is not running here.
  virtual bool Cancel(int64_t id, const std::string& reason) = 0;
  // Takes no more cases; running ones are checkpointed and requeued where
  // they run here (worker threads), or left running where they run
  // without the daemon (cluster jobs). Join() waits for the executor.
  virtual void Drain() = 0;
  virtual void Join() = 0;
  virtual size_t running() const = 0;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_EXECUTOR_H_
