#include "server/sqlite_db.h"

#include <gtest/gtest.h>

#include <string>

#include "absl/strings/str_cat.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

// Every distinct shape of a query (a filter's IN list of 1, 2, … values)
// is its own SQL text; a client asking for ever new shapes must not grow
// a connection's statement cache without bound (seen as web_query_fuzz's
// memory climbing).
TEST(DatabaseTest, TheStatementCacheIsBounded) {
  auto db = Database::Open(test::FreshDatabasePath("sqlite_db_").string());
  ASSERT_TRUE(db.ok()) << db.status();
  const int shapes = 3 * static_cast<int>(Database::kMaxCachedStatements);
  for (int i = 0; i < shapes; ++i) {
    auto s = (*db)->Prepare(absl::StrCat("SELECT ", i));
    ASSERT_TRUE(s.ok()) << s.status();
    auto row = (*s)->Step();
    ASSERT_TRUE(row.ok() && *row);
    EXPECT_EQ((*s)->Int(0), i);
    (*db)->ResetStatements();  // the end of each call's transaction
    EXPECT_LE((*db)->cached_statements(), Database::kMaxCachedStatements);
  }
}

TEST(DatabaseTest, StatementsInUseAreNeverEvicted) {
  auto db = Database::Open(test::FreshDatabasePath("sqlite_db_").string());
  ASSERT_TRUE(db.ok()) << db.status();
  auto held = (*db)->Prepare("SELECT 41 + 1");
  ASSERT_TRUE(held.ok()) << held.status();
  // One transaction using more statements than the cache holds.
  const int more = static_cast<int>(Database::kMaxCachedStatements) + 40;
  for (int i = 0; i < more; ++i) {
    ASSERT_TRUE((*db)->Prepare(absl::StrCat("SELECT ", i)).ok());
  }
  auto row = (*held)->Step();
  ASSERT_TRUE(row.ok() && *row);
  EXPECT_EQ((*held)->Int(0), 42);
  EXPECT_EQ((*db)->cached_statements(), static_cast<size_t>(more) + 1);
  // Once the transaction is over they may go.
  (*db)->ResetStatements();
  ASSERT_TRUE((*db)->Prepare("SELECT 'new shape'").ok());
  EXPECT_EQ((*db)->cached_statements(), 1u);
}

}  // namespace
}  // namespace dynderiv::server
