#ifndef DYNDERIV_SERVER_CASE_OUTCOME_H_
#define DYNDERIV_SERVER_CASE_OUTCOME_H_

#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"

namespace dynderiv::server {

// Writes how a case ended. The outcome must land, or the store would show
// the case RUNNING with nothing running it until the next start. A full
// disk (or a read-only store) that failed the run fails this write too:
// `record` is tried again, with a growing wait, while the error is one the
// store may recover from and `stop` is false (a drain; the next start
// requeues the case). Returns the last error.
absl::Status RecordOutcome(
    const std::string& case_name,
    const std::function<absl::StatusOr<v1::CaseEvent>()>& record,
    const std::function<bool()>& stop);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_OUTCOME_H_
