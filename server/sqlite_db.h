#ifndef DYNDERIV_SERVER_SQLITE_DB_H_
#define DYNDERIV_SERVER_SQLITE_DB_H_

#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::server {

// One prepared statement, reset and rebound for every use. Owned by its
// Database (statements are cached by their SQL text).
class Statement {
 public:
  Statement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, as in SQLite.
  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, double value);
  Statement& Bind(int index, absl::string_view text);
  Statement& BindBlob(int index, const void* data, size_t bytes);
  Statement& BindNull(int index);

  // true: a row is ready; false: done. Errors name the SQL.
  absl::StatusOr<bool> Step();
  // Runs a statement that returns no rows.
  absl::Status Run();

  int64_t Int(int column) const { return sqlite3_column_int64(stmt_, column); }
  double Double(int column) const {
    return sqlite3_column_double(stmt_, column);
  }
  std::string Text(int column) const;
  std::string Blob(int column) const;
  bool IsNull(int column) const {
    return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
  }

  // Clears the bindings and rewinds; done before each use.
  void Reset();

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_;
  absl::Status bind_error_;
};

// One SQLite connection in WAL mode with a busy timeout and foreign keys.
// Not thread-safe: each thread works on its own (see ConnectionPool).
class Database {
 public:
  // Opens (creating) the file. INTERNAL naming the path on failure.
  static absl::StatusOr<std::unique_ptr<Database>> Open(
      const std::string& path);
  ~Database();

  absl::Status Exec(const char* sql);
  // The cached statement for `sql`, reset. REQUIRES: the previous use of
  // the same statement has finished. The queries build their SQL from the
  // filters given (an IN list per repeated filter), so the shapes a client
  // can ask for are many: past kMaxCachedStatements the statements not in
  // use are dropped, and the cache cannot grow without bound.
  absl::StatusOr<Statement*> Prepare(const std::string& sql);
  static constexpr size_t kMaxCachedStatements = 256;
  size_t cached_statements() const { return statements_.size(); }

  // Runs `body` inside BEGIN IMMEDIATE … COMMIT; a failing body (or
  // commit) rolls back. The write lock is taken up front, so two writers
  // never deadlock on a lock upgrade.
  absl::Status WriteTransaction(const std::function<absl::Status()>& body);

  // Resets every statement handed out since the last call. A statement
  // left on a row keeps its read snapshot alive past COMMIT, so a later
  // read on this connection would not see newer commits; the pool calls
  // this before ending each transaction.
  void ResetStatements();

  int64_t LastInsertId() const { return sqlite3_last_insert_rowid(db_); }
  int Changes() const { return sqlite3_changes(db_); }

 private:
  explicit Database(sqlite3* db) : db_(db) {}
  sqlite3* db_;
  std::map<std::string, std::unique_ptr<Statement>> statements_;
  std::vector<Statement*> in_use_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SQLITE_DB_H_
