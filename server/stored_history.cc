#include "server/stored_history.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "solver/run/checkpoint.h"
#include "solver/spec/canonical_spec.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

// The stored history of a resumed run is the checkpoint's: every step up
// to it, exactly as computed, and nothing after it.
absl::Status RestoreHistory(int64_t id, const run::CheckpointState& cp,
                            HistoryStore& history) {
  RETURN_IF_ERROR(history.Truncate(id, -1));
  std::vector<run::StepSample> samples(cp.time.size());
  for (size_t n = 0; n < cp.time.size(); ++n) {
    samples[n].step = static_cast<int>(n);
    samples[n].t = cp.time[n];
    for (size_t c = 0; c < cp.channel_names.size(); ++c) {
      samples[n].channels[cp.channel_names[c]] = cp.channels[c][n];
    }
  }
  return history.Append(id, samples);
}

}  // namespace

absl::StatusOr<bool> PrepareStoredHistory(int64_t case_id,
                                          const std::string& checkpoint_path,
                                          const v1::CaseSpec& spec,
                                          HistoryStore& history,
                                          std::string* notice) {
  notice->clear();
  auto cp = run::ReadCheckpoint(checkpoint_path);
  if (cp.ok() && cp->spec_fingerprint ==
                     spec::CanonicalFingerprint(spec::CanonicalBytes(spec))) {
    RETURN_IF_ERROR(RestoreHistory(case_id, *cp, history));
    *notice = absl::StrCat("resuming from the checkpoint at step ", cp->step);
    return true;
  }
  if (!absl::IsNotFound(cp.status())) {
    *notice = absl::StrCat("ignoring the checkpoint (",
                           cp.ok() ? "another spec" : cp.status().ToString(),
                           "); starting over");
  }
  RETURN_IF_ERROR(history.Truncate(case_id, -1));
  RETURN_IF_ERROR(history.ClearResiduals(case_id));
  return false;
}

}  // namespace dynderiv::server
