#include "server/prepared_cases.h"

namespace dynderiv::server {
namespace {

int64_t CellsOf(const spec::ResolvedCase& c) {
  return c.flow.grid.grid.CellCount();
}

}  // namespace

void PreparedCases::Put(int64_t id,
                        std::shared_ptr<spec::ResolvedCase> prepared) {
  std::lock_guard<std::mutex> lock(mu_);
  const int64_t cells = CellsOf(*prepared);
  if (cells > max_cells_) return;
  while (!entries_.empty() &&
         (entries_.size() >= max_entries_ || cells_ + cells > max_cells_)) {
    cells_ -= CellsOf(*entries_.front().second);
    entries_.pop_front();
  }
  cells_ += cells;
  entries_.emplace_back(id, std::move(prepared));
}

std::shared_ptr<spec::ResolvedCase> PreparedCases::Take(int64_t id,
                                                        uint64_t fingerprint) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->first != id) continue;
    std::shared_ptr<spec::ResolvedCase> found = std::move(it->second);
    cells_ -= CellsOf(*found);
    entries_.erase(it);
    if (found->fingerprint != fingerprint) return nullptr;
    return found;
  }
  return nullptr;
}

size_t PreparedCases::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return entries_.size();
}

}  // namespace dynderiv::server
