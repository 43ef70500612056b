#ifndef DYNDERIV_SERVER_INSTANCE_LOCK_H_
#define DYNDERIV_SERVER_INSTANCE_LOCK_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace dynderiv::server {

// One daemon per database and per data directory: an exclusive flock(2) on
// "<db>.lock" and "<data_dir>/dynderivd.lock", held for the daemon's life.
// Two daemons on one store would both requeue its RUNNING cases and write
// the same checkpoints. The kernel drops the locks when the process ends,
// however it ends (a kill -9 leaves no stale lock to clean up).
class InstanceLock {
 public:
  // FAILED_PRECONDITION naming the path and the pid of the daemon holding
  // it; INTERNAL when a lock file cannot be created.
  static absl::StatusOr<InstanceLock> Acquire(const std::string& db_path,
                                              const std::string& data_dir);

  InstanceLock(InstanceLock&& other) noexcept;
  InstanceLock& operator=(InstanceLock&& other) noexcept;
  InstanceLock(const InstanceLock&) = delete;
  InstanceLock& operator=(const InstanceLock&) = delete;
  ~InstanceLock();

 private:
  InstanceLock() = default;
  std::vector<int> fds_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_INSTANCE_LOCK_H_
