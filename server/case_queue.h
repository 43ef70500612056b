#ifndef DYNDERIV_SERVER_CASE_QUEUE_H_
#define DYNDERIV_SERVER_CASE_QUEUE_H_

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <tuple>

namespace dynderiv::server {

// The cases waiting for a worker: highest priority first, first come first
// served within a priority. The store holds the durable copy (state
// QUEUED); this is its in-memory index, rebuilt from the store on start.
class CaseQueue {
 public:
  explicit CaseQueue(size_t capacity) : capacity_(capacity) {}

  // Whether another case fits.
  bool HasRoom() const;
  // REQUIRES: the case is QUEUED in the store. Recovery and drain may go
  // past the capacity (cases already accepted are never refused).
  void Push(int64_t id, int priority);
  // Blocks until a case is waiting or the queue is closed (nullopt).
  std::optional<int64_t> Pop();
  // Removes a waiting case; false if it was not waiting.
  bool Remove(int64_t id);
  // Wakes every Pop() with nullopt, now and from now on.
  void Close();
  size_t size() const;
  size_t capacity() const { return capacity_; }

 private:
  // (−priority, arrival, id): the set's order is the service order.
  using Entry = std::tuple<int, uint64_t, int64_t>;
  const size_t capacity_;
  mutable std::mutex mu_;
  std::condition_variable ready_;
  std::set<Entry> waiting_;
  uint64_t arrivals_ = 0;
  bool closed_ = false;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_QUEUE_H_
