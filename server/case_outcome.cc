#include "server/case_outcome.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "server/server_log.h"

namespace dynderiv::server {
namespace {

// Whether a failed store write may succeed later: space freed, the
// filesystem writable again, a lock released. A refused transition (the
// case gone, or in another state) will not.
bool StoreMayRecover(const absl::Status& s) {
  return absl::IsResourceExhausted(s) || absl::IsInternal(s) ||
         absl::IsUnavailable(s);
}

}  // namespace

absl::Status RecordOutcome(
    const std::string& name,
    const std::function<absl::StatusOr<v1::CaseEvent>()>& record,
    const std::function<bool()>& stop) {
  absl::StatusOr<v1::CaseEvent> event = record();
  for (auto wait = std::chrono::milliseconds(500);
       !event.ok() && StoreMayRecover(event.status()) && !stop();
       wait = std::min(2 * wait, std::chrono::milliseconds(10000))) {
    LogError(name, ": cannot record the outcome (", event.status(),
             "); trying again in ", wait.count(), " ms");
    std::this_thread::sleep_for(wait);
    event = record();
  }
  if (!event.ok()) {
    LogError(name, ": cannot record the outcome: ", event.status(),
             "; the next start requeues it");
  }
  return event.status();
}

}  // namespace dynderiv::server
