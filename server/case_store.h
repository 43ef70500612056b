#ifndef DYNDERIV_SERVER_CASE_STORE_H_
#define DYNDERIV_SERVER_CASE_STORE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"
#include "server/case_index.h"
#include "server/connection_pool.h"

namespace dynderiv::server {

// A validated case on its way into the store.
struct NewCase {
  v1::CaseSpec spec;
  std::string spec_hash;
  std::string request_id;  // empty: none
  int priority = 0;
  std::string owner;
  bool force = false;
  // False: only an existing case may be returned (the queue is full).
  bool may_insert = true;
  CaseIndex index;
};

struct SubmitOutcome {
  v1::Case c;
  bool existing = false;
  // The QUEUED state event of a new case.
  std::optional<v1::CaseEvent> event;
};

// The cases table and each case's event log. Every state change appends a
// state event in the same transaction, so the log and the row never
// disagree, and sequences are strictly increasing per case.
class CaseStore {
 public:
  explicit CaseStore(ConnectionPool& pool) : pool_(pool) {}

  // In one transaction: an earlier case of the same request_id is
  // returned as it is; otherwise (unless force) a QUEUED, RUNNING or
  // SUCCEEDED case of the same spec hash; otherwise a new QUEUED case
  // (unless !may_insert: then `existing` is false and nothing is stored).
  absl::StatusOr<SubmitOutcome> Insert(const NewCase& c);

  // The case Insert would return as existing for these keys, if any (a
  // read: the cheap look before a submission's grid is built; Insert looks
  // again in its own transaction).
  absl::StatusOr<std::optional<v1::Case>> FindExisting(
      const std::string& request_id, const std::string& spec_hash, bool force);

  // NOT_FOUND naming the id.
  absl::StatusOr<v1::Case> Get(int64_t id);
  // REQUIRES: the request was validated (page_size in 1..1000).
  absl::StatusOr<v1::ListCasesResponse> List(const v1::ListCasesRequest& r,
                                             uint32_t page_size);
  // Ids in `state`, by priority (highest first), then submission order.
  absl::StatusOr<std::vector<int64_t>> IdsInState(v1::CaseState state);

  // Moves a case to `to` (start_time on RUNNING, end_time on a finished
  // state, `error` kept for FAILED and CANCELLED) and logs the change.
  absl::StatusOr<v1::CaseEvent> Transition(int64_t id, v1::CaseState to,
                                           const std::string& error = "");
  // QUEUED becomes RUNNING (returns its event); nullopt when the case is
  // no longer QUEUED (cancelled while a worker picked it up).
  absl::StatusOr<std::optional<v1::CaseEvent>> StartIfQueued(int64_t id);
  // SUCCEEDED together with its derivatives, in one transaction.
  absl::StatusOr<v1::CaseEvent> Succeed(
      int64_t id, const v1::GetDerivativesResponse& derivatives);
  // A QUEUED case becomes CANCELLED (returns its event); a RUNNING one is
  // left to its worker (returns nullopt); FAILED_PRECONDITION naming the
  // state for a finished one.
  absl::StatusOr<std::optional<v1::CaseEvent>> CancelIfQueued(int64_t id);

  // Logs an event (sequence and time assigned); a progress event also
  // becomes the case's current progress.
  absl::StatusOr<v1::CaseEvent> Append(int64_t id, v1::CaseEvent event);
  // At most `limit` events after `after_sequence`, in order.
  absl::StatusOr<std::vector<v1::CaseEvent>> EventsAfter(
      int64_t id, uint64_t after_sequence, int limit);
  // The sequence of the case's latest event (0: none).
  absl::StatusOr<uint64_t> LastSequence(int64_t id);

 private:
  ConnectionPool& pool_;
};

// Whether a case in `state` has finished for good.
bool IsFinished(v1::CaseState state);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_STORE_H_
