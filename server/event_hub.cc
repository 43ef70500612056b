#include "server/event_hub.h"

namespace dynderiv::server {

uint64_t EventHub::Subscribe(int64_t case_id, Listener listener) {
  std::lock_guard<std::mutex> lock(mu_);
  const uint64_t token = next_token_++;
  listeners_.emplace(case_id, std::make_pair(token, std::move(listener)));
  return token;
}

void EventHub::Unsubscribe(uint64_t token) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = listeners_.begin(); it != listeners_.end(); ++it) {
    if (it->second.first == token) {
      listeners_.erase(it);
      return;
    }
  }
}

void EventHub::Notify(int64_t case_id) {
  std::lock_guard<std::mutex> lock(mu_);
  auto [begin, end] = listeners_.equal_range(case_id);
  for (auto it = begin; it != end; ++it) it->second.second();
}

}  // namespace dynderiv::server
