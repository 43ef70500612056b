#ifndef DYNDERIV_SERVER_EVENT_HUB_H_
#define DYNDERIV_SERVER_EVENT_HUB_H_

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

namespace dynderiv::server {

// Tells the watchers of a case that its event log grew. The log itself is
// in the store (CaseStore::EventsAfter), so a watcher that was slow, or
// reconnects, reads what it missed from there; the hub only wakes it.
class EventHub {
 public:
  // Called on the notifying thread; must not block (it runs under the
  // hub's lock, which is what makes Unsubscribe a barrier).
  using Listener = std::function<void()>;

  uint64_t Subscribe(int64_t case_id, Listener listener);
  // After it returns the listener is not running and never runs again.
  void Unsubscribe(uint64_t token);
  void Notify(int64_t case_id);

 private:
  std::mutex mu_;
  uint64_t next_token_ = 1;
  std::multimap<int64_t, std::pair<uint64_t, Listener>> listeners_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_EVENT_HUB_H_
