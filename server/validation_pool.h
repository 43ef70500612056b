#ifndef DYNDERIV_SERVER_VALIDATION_POOL_H_
#define DYNDERIV_SERVER_VALIDATION_POOL_H_

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dynderiv::server {

// A few threads for the expensive part of admitting a case (its grid), so
// that gRPC's callback threads never build one. Bounded: a burst of
// submissions past `max_pending` waiting tasks is told to come back later
// instead of piling up without end.
class ValidationPool {
 public:
  // REQUIRES: threads >= 1, max_pending >= 1.
  ValidationPool(int threads, int max_pending);
  // Close()s.
  ~ValidationPool();

  ValidationPool(const ValidationPool&) = delete;
  ValidationPool& operator=(const ValidationPool&) = delete;

  // False when `max_pending` tasks are waiting already or the pool is
  // closed; the task is then not run.
  bool TrySchedule(std::function<void()> task);

  // Refuses new tasks, runs every accepted one, and returns once all have
  // finished and the threads have stopped. Idempotent.
  void Close();

 private:
  void Work();

  const size_t max_pending_;
  std::mutex mu_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> pending_;
  bool closed_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_VALIDATION_POOL_H_
