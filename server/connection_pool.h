#ifndef DYNDERIV_SERVER_CONNECTION_POOL_H_
#define DYNDERIV_SERVER_CONNECTION_POOL_H_

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/sqlite_db.h"

namespace dynderiv::server {

// The daemon's SQLite connections: each thread that touches the store
// borrows one for the duration of a call, so no connection is ever shared
// between threads, and at most as many exist as threads worked at once.
// Writes are serialized inside the process before BEGIN IMMEDIATE, so the
// daemon's own writers never meet SQLITE_BUSY; the busy timeout is only for
// another process (a `sqlite3` shell) holding the write lock.
class ConnectionPool {
 public:
  // Opens the database file and brings its schema to the current version
  // (see schema.h).
  static absl::StatusOr<std::unique_ptr<ConnectionPool>> Open(
      const std::string& path);

  // A read in one transaction (a consistent snapshot across statements).
  absl::Status Read(const std::function<absl::Status(Database&)>& body);
  // A write in one BEGIN IMMEDIATE transaction; rolled back if `body`
  // fails.
  absl::Status Write(const std::function<absl::Status(Database&)>& body);

  const std::string& path() const { return path_; }

 private:
  explicit ConnectionPool(std::string path) : path_(std::move(path)) {}
  absl::StatusOr<std::unique_ptr<Database>> Borrow();
  void Return(std::unique_ptr<Database> db);

  std::string path_;
  std::mutex idle_mu_;
  std::vector<std::unique_ptr<Database>> idle_;
  std::mutex write_mu_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CONNECTION_POOL_H_
