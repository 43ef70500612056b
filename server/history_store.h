#ifndef DYNDERIV_SERVER_HISTORY_STORE_H_
#define DYNDERIV_SERVER_HISTORY_STORE_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "server/connection_pool.h"
#include "solver/run/run_observer.h"

namespace dynderiv::server {

// A slice of a case's time history, column by column.
struct HistorySlice {
  std::vector<std::string> channels;
  std::vector<uint64_t> steps;
  std::vector<std::vector<double>> columns;  // one per channel
  // The step to continue from, or -1 when the history has no more rows.
  int64_t next_step = -1;
};

// Per-step samples (one row per physical step, the channels packed in the
// case's channel order) and the residuals of steady solves.
class HistoryStore {
 public:
  explicit HistoryStore(ConnectionPool& pool) : pool_(pool) {}

  // Appends in one transaction. A step stored twice is an error
  // (ALREADY_EXISTS), never a silent duplicate. The first append of a case
  // fixes its channel list; later samples must carry the same channels.
  absl::Status Append(int64_t case_id,
                      const std::vector<run::StepSample>& samples);
  // Drops every sample after `last_step` (-1: all).
  absl::Status Truncate(int64_t case_id, int64_t last_step);
  absl::Status ClearResiduals(int64_t case_id);
  // Drops every residual after `last_iteration` (-1: all).
  absl::Status TruncateResiduals(int64_t case_id, int64_t last_iteration);
  // The steps the case has stored: their count and the highest (-1: none).
  absl::StatusOr<std::pair<int64_t, int64_t>> Extent(int64_t case_id);
  absl::Status AppendResiduals(
      int64_t case_id, const std::vector<std::pair<int, double>>& residuals);
  absl::StatusOr<std::vector<std::pair<int, double>>> Residuals(
      int64_t case_id);

  // Up to `limit` samples from `from_step`, every `stride`-th, of the
  // named channels ("t" and the stored ones; empty: all). INVALID_ARGUMENT
  // naming an unknown channel and listing the known ones.
  absl::StatusOr<HistorySlice> Read(int64_t case_id,
                                    const std::vector<std::string>& channels,
                                    uint64_t from_step, uint32_t stride,
                                    uint32_t limit);

 private:
  ConnectionPool& pool_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_HISTORY_STORE_H_
