#include "server/sqlite_db.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

absl::Status SqliteError(sqlite3* db, absl::string_view what) {
  const int code = sqlite3_extended_errcode(db);
  const std::string text =
      absl::StrCat("sqlite: ", what, ": ", sqlite3_errmsg(db));
  // A constraint is the caller's conflict; anything else is the store's.
  if ((code & 0xff) == SQLITE_CONSTRAINT) return absl::AlreadyExistsError(text);
  if ((code & 0xff) == SQLITE_FULL) return absl::ResourceExhaustedError(text);
  // Another process holds the write lock past the busy timeout: try again.
  if ((code & 0xff) == SQLITE_BUSY || (code & 0xff) == SQLITE_LOCKED) {
    return absl::UnavailableError(text);
  }
  return absl::InternalError(text);
}

}  // namespace

Statement& Statement::Bind(int index, int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK)
    bind_error_ = SqliteError(db_, "bind");
  return *this;
}

Statement& Statement::Bind(int index, double value) {
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK)
    bind_error_ = SqliteError(db_, "bind");
  return *this;
}

Statement& Statement::Bind(int index, absl::string_view text) {
  if (sqlite3_bind_text(stmt_, index, text.data(), int(text.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    bind_error_ = SqliteError(db_, "bind");
  return *this;
}

Statement& Statement::BindBlob(int index, const void* data, size_t bytes) {
  // SQLite reads a null pointer as NULL; an empty blob must stay a blob.
  static const char kEmpty = 0;
  if (sqlite3_bind_blob(stmt_, index, bytes == 0 ? &kEmpty : data, int(bytes),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    bind_error_ = SqliteError(db_, "bind");
  return *this;
}

Statement& Statement::BindNull(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK)
    bind_error_ = SqliteError(db_, "bind");
  return *this;
}

absl::StatusOr<bool> Statement::Step() {
  if (!bind_error_.ok()) return bind_error_;
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return SqliteError(db_, sqlite3_sql(stmt_));
}

absl::Status Statement::Run() { return Step().status(); }

std::string Statement::Text(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     sqlite3_column_bytes(stmt_, column));
}

std::string Statement::Blob(int column) const {
  const void* data = sqlite3_column_blob(stmt_, column);
  if (data == nullptr) return {};
  return std::string(static_cast<const char*>(data),
                     sqlite3_column_bytes(stmt_, column));
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
  bind_error_ = absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<Database>> Database::Open(
    const std::string& path) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(
      path.c_str(), &db,
      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
      nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    return absl::InternalError(
        absl::StrCat("cannot open the database ", path, ": ", message));
  }
  std::unique_ptr<Database> database(new Database(db));
  // Readers never wait for the writer in WAL mode; a writer waits up to
  // 10 s for another process's write lock (the daemon's own writers are
  // serialized before they get here).
  sqlite3_busy_timeout(db, 10000);
  for (const char* pragma :
       {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL",
        "PRAGMA foreign_keys=ON"}) {
    if (auto s = database->Exec(pragma); !s.ok()) {
      return absl::InternalError(
          absl::StrCat("cannot open the database ", path, ": ", s.message()));
    }
  }
  return database;
}

Database::~Database() {
  statements_.clear();
  sqlite3_close(db_);
}

absl::Status Database::Exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    absl::Status s = SqliteError(db_, sql);
    sqlite3_free(error);
    return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<Statement*> Database::Prepare(const std::string& sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end()) {
    if (statements_.size() >= kMaxCachedStatements) {
      std::erase_if(statements_, [this](const auto& entry) {
        return std::find(in_use_.begin(), in_use_.end(), entry.second.get()) ==
               in_use_.end();
      });
    }
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db_, sql.c_str(), int(sql.size()),
                           SQLITE_PREPARE_PERSISTENT, &stmt,
                           nullptr) != SQLITE_OK) {
      return SqliteError(db_, sql);
    }
    it = statements_.emplace(sql, std::make_unique<Statement>(db_, stmt)).first;
  }
  it->second->Reset();
  in_use_.push_back(it->second.get());
  return it->second.get();
}

void Database::ResetStatements() {
  for (Statement* s : in_use_) s->Reset();
  in_use_.clear();
}

absl::Status Database::WriteTransaction(
    const std::function<absl::Status()>& body) {
  RETURN_IF_ERROR(Exec("BEGIN IMMEDIATE"));
  absl::Status s = body();
  ResetStatements();
  if (s.ok()) s = Exec("COMMIT");
  if (!s.ok()) Exec("ROLLBACK").IgnoreError();
  return s;
}

}  // namespace dynderiv::server
