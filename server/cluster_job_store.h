#ifndef DYNDERIV_SERVER_CLUSTER_JOB_STORE_H_
#define DYNDERIV_SERVER_CLUSTER_JOB_STORE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/connection_pool.h"

namespace dynderiv::server {

// The cluster job that runs a case now.
struct ClusterJob {
  int64_t case_id = 0;
  std::string job_id;
  int attempt = 1;           // 1 for the first job of the case
  std::string token_digest;  // SHA-256 of the job's worker token
  // The last report batch applied (ReportRequest.sequence).
  uint64_t report_sequence = 0;
  // The checkpoint step of a worker stopped by a signal; -1: none.
  int64_t interrupted_at_step = -1;
};

// The cluster_jobs table: which job runs which case, so a daemon that
// restarts follows its jobs instead of starting them again.
class ClusterJobStore {
 public:
  explicit ClusterJobStore(ConnectionPool& pool) : pool_(pool) {}

  // Inserts or replaces the case's job.
  absl::Status Put(const ClusterJob& job);
  absl::StatusOr<std::optional<ClusterJob>> Get(int64_t case_id);
  absl::Status SetReportSequence(int64_t case_id, uint64_t sequence);
  absl::Status SetInterrupted(int64_t case_id, int64_t step);
  absl::Status Remove(int64_t case_id);

 private:
  ConnectionPool& pool_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CLUSTER_JOB_STORE_H_
