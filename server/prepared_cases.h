#ifndef DYNDERIV_SERVER_PREPARED_CASES_H_
#define DYNDERIV_SERVER_PREPARED_CASES_H_

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

#include "solver/spec/resolved_case.h"

namespace dynderiv::server {

// Cases resolved with their grid at submission, kept for the worker that
// runs them so it does not build the grid again. Bounded by entries and by
// cells (grids are the memory): past either, the oldest is dropped and its
// worker builds the grid itself, as it does for every case after a restart.
class PreparedCases {
 public:
  // REQUIRES: max_entries >= 1, max_cells >= 1.
  PreparedCases(int max_entries, int64_t max_cells)
      : max_entries_(size_t(max_entries)), max_cells_(max_cells) {}

  // REQUIRES: prepared->grid_built.
  void Put(int64_t id, std::shared_ptr<spec::ResolvedCase> prepared);

  // The case prepared for `id`, removed from here; null when there is
  // none, or when its fingerprint is not `fingerprint` (the case the
  // store holds is not the one prepared).
  std::shared_ptr<spec::ResolvedCase> Take(int64_t id, uint64_t fingerprint);

  size_t size() const;

 private:
  const size_t max_entries_;
  const int64_t max_cells_;
  mutable std::mutex mu_;
  std::deque<std::pair<int64_t, std::shared_ptr<spec::ResolvedCase>>> entries_;
  int64_t cells_ = 0;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_PREPARED_CASES_H_
