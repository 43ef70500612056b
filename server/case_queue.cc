#include "server/case_queue.h"

namespace dynderiv::server {

bool CaseQueue::HasRoom() const {
  std::lock_guard<std::mutex> lock(mu_);
  return waiting_.size() < capacity_;
}

void CaseQueue::Push(int64_t id, int priority) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    waiting_.emplace(-priority, arrivals_++, id);
  }
  ready_.notify_one();
}

std::optional<int64_t> CaseQueue::Pop() {
  std::unique_lock<std::mutex> lock(mu_);
  ready_.wait(lock, [&] { return closed_ || !waiting_.empty(); });
  if (closed_) return std::nullopt;
  const int64_t id = std::get<2>(*waiting_.begin());
  waiting_.erase(waiting_.begin());
  return id;
}

bool CaseQueue::Remove(int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = waiting_.begin(); it != waiting_.end(); ++it) {
    if (std::get<2>(*it) == id) {
      waiting_.erase(it);
      return true;
    }
  }
  return false;
}

void CaseQueue::Close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
  }
  ready_.notify_all();
}

size_t CaseQueue::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return waiting_.size();
}

}  // namespace dynderiv::server
