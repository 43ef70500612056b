#ifndef DYNDERIV_SERVER_STORE_RECORD_SINK_H_
#define DYNDERIV_SERVER_STORE_RECORD_SINK_H_

#include <cstdint>

#include "absl/status/status.h"
#include "server/case_store.h"
#include "server/event_hub.h"
#include "server/history_store.h"
#include "server/run_record.h"

namespace dynderiv::server {

// Into the store: samples and residuals appended, events logged, watchers
// woken.
class StoreRecordSink : public RunRecordSink {
 public:
  StoreRecordSink(int64_t case_id, CaseStore& cases, HistoryStore& history,
                  EventHub& hub)
      : case_id_(case_id), cases_(cases), history_(history), hub_(hub) {}

  absl::Status Record(RunRecordBatch batch) override;
  // Record() for a batch that may have been stored already (sent again
  // after its answer was lost): the samples from its first step on and the
  // residuals from its first iteration on are dropped first.
  absl::Status Replace(RunRecordBatch batch);

 private:
  const int64_t case_id_;
  CaseStore& cases_;
  HistoryStore& history_;
  EventHub& hub_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_STORE_RECORD_SINK_H_
