#include "server/validation_pool.h"

namespace dynderiv::server {

ValidationPool::ValidationPool(int threads, int max_pending)
    : max_pending_(size_t(max_pending)) {
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Work(); });
}

ValidationPool::~ValidationPool() { Close(); }

bool ValidationPool::TrySchedule(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (closed_ || pending_.size() >= max_pending_) return false;
    pending_.push_back(std::move(task));
  }
  ready_.notify_one();
  return true;
}

void ValidationPool::Close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
  }
  ready_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void ValidationPool::Work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mu_);
      ready_.wait(lock, [this] { return closed_ || !pending_.empty(); });
      // Closed: finish what was accepted (each task answers an RPC).
      if (pending_.empty()) return;
      task = std::move(pending_.front());
      pending_.pop_front();
    }
    task();
  }
}

}  // namespace dynderiv::server
