#ifndef DYNDERIV_SERVER_SCHEMA_H_
#define DYNDERIV_SERVER_SCHEMA_H_

#include "absl/status/status.h"
#include "server/sqlite_db.h"

namespace dynderiv::server {

// The store's schema version this build writes.
inline constexpr int kSchemaVersion = 16;

// Brings the database to `target` (kSchemaVersion; tests stop earlier) by
// applying each migration after PRAGMA user_version in its own
// transaction. FAILED_PRECONDITION for a database written by a newer
// dynderiv (never downgraded in place).
absl::Status MigrateSchema(Database& db, int target = kSchemaVersion);

// PRAGMA user_version of `db`.
absl::StatusOr<int> SchemaVersion(Database& db);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SCHEMA_H_
