#ifndef DYNDERIV_SOLVER_RUN_CANCEL_TOKEN_H_
#define DYNDERIV_SOLVER_RUN_CANCEL_TOKEN_H_

#include <atomic>

namespace dynderiv::run {

// A request to stop a run, set from any thread (a signal handler, the
// daemon's CancelCase) and checked by the runner once per physical step.
class CancelToken {
 public:
  void Cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_CANCEL_TOKEN_H_
