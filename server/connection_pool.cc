#include "server/connection_pool.h"

#include "server/schema.h"
#include "server/server_log.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {

absl::StatusOr<std::unique_ptr<ConnectionPool>> ConnectionPool::Open(
    const std::string& path) {
  std::unique_ptr<ConnectionPool> pool(new ConnectionPool(path));
  ASSIGN_OR_RETURN(auto db, Database::Open(path));
  RETURN_IF_ERROR(MigrateSchema(*db));
  pool->Return(std::move(db));
  return pool;
}

absl::StatusOr<std::unique_ptr<Database>> ConnectionPool::Borrow() {
  {
    std::lock_guard<std::mutex> lock(idle_mu_);
    if (!idle_.empty()) {
      std::unique_ptr<Database> db = std::move(idle_.back());
      idle_.pop_back();
      return db;
    }
  }
  return Database::Open(path_);
}

void ConnectionPool::Return(std::unique_ptr<Database> db) {
  std::lock_guard<std::mutex> lock(idle_mu_);
  idle_.push_back(std::move(db));
}

absl::Status ConnectionPool::Read(
    const std::function<absl::Status(Database&)>& body) {
  ASSIGN_OR_RETURN(auto db, Borrow());
  absl::Status s = db->Exec("BEGIN");
  if (s.ok()) {
    s = body(*db);
    db->ResetStatements();
    // A read-only transaction has nothing to keep; COMMIT only ends it.
    absl::Status end = db->Exec(s.ok() ? "COMMIT" : "ROLLBACK");
    if (s.ok()) s = end;
  }
  Return(std::move(db));
  return s;
}

absl::Status ConnectionPool::Write(
    const std::function<absl::Status(Database&)>& body) {
  ASSIGN_OR_RETURN(auto db, Borrow());
  absl::Status s;
  {
    std::lock_guard<std::mutex> lock(write_mu_);
    // Each try waits out the busy timeout; the transaction was rolled back,
    // so `body` runs again from the start. A write is delayed, never lost.
    for (int attempt = 1;; ++attempt) {
      s = db->WriteTransaction([&] { return body(*db); });
      if (!absl::IsUnavailable(s)) break;
      LogWarning("another process holds the write lock of ", path_, " (try ",
                 attempt, "): ", s.message(), "; waiting");
    }
  }
  Return(std::move(db));
  return s;
}

}  // namespace dynderiv::server
