#include "server/store_record_sink.h"

#include "solver/status/status_macros.h"

namespace dynderiv::server {

absl::Status StoreRecordSink::Record(RunRecordBatch batch) {
  RETURN_IF_ERROR(history_.Append(case_id_, batch.samples));
  RETURN_IF_ERROR(history_.AppendResiduals(case_id_, batch.residuals));
  for (v1::CaseEvent& event : batch.events) {
    RETURN_IF_ERROR(cases_.Append(case_id_, std::move(event)).status());
  }
  if (!batch.empty()) hub_.Notify(case_id_);
  return absl::OkStatus();
}

absl::Status StoreRecordSink::Replace(RunRecordBatch batch) {
  if (!batch.samples.empty()) {
    RETURN_IF_ERROR(
        history_.Truncate(case_id_, int64_t{batch.samples.front().step} - 1));
  }
  if (!batch.residuals.empty()) {
    RETURN_IF_ERROR(history_.TruncateResiduals(
        case_id_, int64_t{batch.residuals.front().first} - 1));
  }
  return Record(std::move(batch));
}

}  // namespace dynderiv::server
