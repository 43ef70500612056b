#ifndef DYNDERIV_SERVER_STORED_HISTORY_H_
#define DYNDERIV_SERVER_STORED_HISTORY_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "server/history_store.h"

namespace dynderiv::server {

// Before a run of the stored case: true when it continues from the
// checkpoint at `checkpoint_path` (one of this spec), with the stored
// history made the checkpoint's (a crash may have come between a
// checkpoint and the store's copy of its last steps, and the steps after
// it are computed again); false when it starts over, with the stored
// history cleared. `notice` says which, for the case's events.
absl::StatusOr<bool> PrepareStoredHistory(int64_t case_id,
                                          const std::string& checkpoint_path,
                                          const v1::CaseSpec& spec,
                                          HistoryStore& history,
                                          std::string* notice);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_STORED_HISTORY_H_
