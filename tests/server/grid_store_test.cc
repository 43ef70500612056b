// Uploaded grids (issue 16): an upload is checked whole before anything is
// kept, the same bytes are kept once however many own them, and only an
// owner or the admin role sees a grid.
#include "server/grid_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/escaping.h"
#include "server/connection_pool.h"
#include "server/grid_upload.h"
#include "server/token_digest.h"
#include "solver/grid/plot3d.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/status/field_violation.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A 5 x 4 x 3 node box, written as binary Plot3D: its bytes.
std::string BoxPlot3d(const fs::path& dir) {
  grid::StructuredBlock b(5, 4, 3);
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 5; ++i)
        b.SetPoint(i, j, k, {0.1 * i, 0.2 * j, 1.0 * k});
    }
  }
  const fs::path path = dir / "box.xyz";
  EXPECT_TRUE(
      grid::WritePlot3d({b}, path.string(), grid::Plot3dFormat::kBinary).ok());
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string Sha256Hex(const std::string& bytes) {
  return absl::BytesToHexString(TokenDigest(bytes));
}

v1::UploadGridRequest::Header HeaderOf(const std::string& bytes) {
  v1::UploadGridRequest::Header h;
  h.set_name("box.xyz");
  h.set_format(v1::PLOT3D);
  h.set_size_bytes(bytes.size());
  h.set_sha256(Sha256Hex(bytes));
  return h;
}

// Files in the store's directory, temporaries included.
std::vector<std::string> Files(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class GridStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("grid_store_" +
         std::string(
             ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto pool =
        ConnectionPool::Open(test::FreshDatabasePath("grid_store_").string());
    ASSERT_TRUE(pool.ok()) << pool.status();
    pool_ = *std::move(pool);
    store_ = std::make_unique<GridStore>(*pool_, (dir_ / "grids").string());
    bytes_ = BoxPlot3d(dir_);
  }

  // The whole upload in chunks of `chunk` bytes.
  absl::StatusOr<CheckedGridFile> Upload(const v1::UploadGridRequest::Header& h,
                                         const std::string& bytes,
                                         size_t chunk = 100) {
    auto upload = GridUpload::Begin(h, store_->dir(), limits_);
    if (!upload.ok()) return upload.status();
    for (size_t at = 0; at < bytes.size(); at += chunk) {
      absl::Status s = (*upload)->Append(bytes.substr(at, chunk));
      if (!s.ok()) return s;
    }
    return (*upload)->Finish();
  }

  fs::path dir_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<GridStore> store_;
  std::string bytes_;
  GridUploadLimits limits_;
  const Principal alice_{"alice", Role::kSubmit};
  const Principal bob_{"bob", Role::kSubmit};
  const Principal root_{"root", Role::kAdmin};
};

TEST_F(GridStoreTest, BadHeadersAreRefusedNamingEveryField) {
  v1::UploadGridRequest::Header h;
  h.set_name("a/b");
  h.set_sha256("XYZ");
  auto upload = GridUpload::Begin(h, store_->dir(), limits_);
  ASSERT_TRUE(absl::IsInvalidArgument(upload.status()));
  std::vector<std::string> fields;
  for (const FieldViolation& v : FieldViolationsOf(upload.status())) {
    fields.push_back(v.path);
  }
  EXPECT_THAT(fields, ::testing::UnorderedElementsAre(
                          "header.name", "header.format", "header.size_bytes",
                          "header.sha256"));
  limits_.max_bytes = 100;
  auto big = GridUpload::Begin(HeaderOf(bytes_), store_->dir(), limits_);
  EXPECT_TRUE(absl::IsResourceExhausted(big.status())) << big.status();
  EXPECT_THAT(big.status().message(), HasSubstr("limits.max_grid_bytes"));
  EXPECT_TRUE(Files(store_->dir()).empty());
}

TEST_F(GridStoreTest, CorruptUploadsStoreNothing) {
  std::string flipped = bytes_;
  flipped[flipped.size() / 2] ^= 1;
  auto wrong_hash = Upload(HeaderOf(bytes_), flipped);
  ASSERT_TRUE(absl::IsInvalidArgument(wrong_hash.status()));
  EXPECT_THAT(wrong_hash.status().message(), HasSubstr("header.sha256"));

  auto truncated =
      Upload(HeaderOf(bytes_), bytes_.substr(0, bytes_.size() - 8));
  ASSERT_TRUE(absl::IsInvalidArgument(truncated.status()));
  EXPECT_THAT(truncated.status().message(), HasSubstr("truncated"));

  auto longer = Upload(HeaderOf(bytes_), bytes_ + "extra");
  ASSERT_TRUE(absl::IsInvalidArgument(longer.status()));
  EXPECT_THAT(longer.status().message(), HasSubstr("more bytes"));

  const std::string junk(bytes_.size(), 'x');
  auto not_a_grid = Upload(HeaderOf(junk), junk);
  ASSERT_TRUE(absl::IsInvalidArgument(not_a_grid.status()));
  EXPECT_THAT(not_a_grid.status().message(),
              HasSubstr("does not load as a Plot3D grid"));

  limits_.max_cells = 10;  // the box has 24
  auto too_many = Upload(HeaderOf(bytes_), bytes_);
  EXPECT_TRUE(absl::IsResourceExhausted(too_many.status()))
      << too_many.status();
  EXPECT_TRUE(Files(store_->dir()).empty());
  auto listed = store_->List(root_);
  ASSERT_TRUE(listed.ok());
  EXPECT_TRUE(listed->empty());
}

TEST_F(GridStoreTest, SameBytesAreKeptOnceWithTheirOwners) {
  auto checked = Upload(HeaderOf(bytes_), bytes_);
  ASSERT_TRUE(checked.ok()) << checked.status();
  EXPECT_EQ(checked->blocks, 1u);
  EXPECT_EQ(checked->cells, 4u * 3u * 2u);
  auto first = store_->Add(*checked, alice_);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_FALSE(first->existing());
  const std::string sha = Sha256Hex(bytes_);
  EXPECT_EQ(first->sha256(), sha);
  // The file the solver loads for grid.uploaded_grid.
  EXPECT_EQ(Files(store_->dir()), std::vector<std::string>{sha + ".xyz"});
  EXPECT_TRUE(fs::exists(spec::UploadedGridFile(store_->dir(), sha, false)));

  auto again = Upload(HeaderOf(bytes_), bytes_, 7);
  ASSERT_TRUE(again.ok());
  auto second = store_->Add(*again, bob_);
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second->existing());
  EXPECT_THAT(second->owners(), ::testing::ElementsAre("bob"));
  EXPECT_EQ(Files(store_->dir()).size(), 1u);
  auto seen = store_->Get(sha, root_);
  ASSERT_TRUE(seen.ok());
  EXPECT_THAT(seen->owners(), ::testing::ElementsAre("alice", "bob"));

  // Each owner lets go; the file goes with the last.
  auto kept = store_->Delete(sha, alice_);
  ASSERT_TRUE(kept.ok()) << kept.status();
  EXPECT_FALSE(*kept);
  EXPECT_TRUE(absl::IsPermissionDenied(store_->Get(sha, alice_).status()));
  auto gone = store_->Delete(sha, bob_);
  ASSERT_TRUE(gone.ok());
  EXPECT_TRUE(*gone);
  EXPECT_TRUE(Files(store_->dir()).empty());
  EXPECT_TRUE(absl::IsNotFound(store_->Get(sha, root_).status()));
}

TEST_F(GridStoreTest, OthersNeedTheAdminRole) {
  auto checked = Upload(HeaderOf(bytes_), bytes_);
  ASSERT_TRUE(checked.ok());
  ASSERT_TRUE(store_->Add(*checked, alice_).ok());
  const std::string sha = Sha256Hex(bytes_);
  for (const absl::Status& s :
       {store_->Get(sha, bob_).status(), store_->Delete(sha, bob_).status(),
        store_->CheckUse(sha, bob_, "spec.grid.uploaded_grid")}) {
    EXPECT_TRUE(absl::IsPermissionDenied(s)) << s;
    EXPECT_THAT(s.message(), HasSubstr("admin role"));
  }
  auto bobs = store_->List(bob_);
  ASSERT_TRUE(bobs.ok());
  EXPECT_TRUE(bobs->empty());
  EXPECT_TRUE(store_->CheckUse(sha, alice_, "spec.grid.uploaded_grid").ok());
  EXPECT_TRUE(store_->CheckUse(sha, root_, "spec.grid.uploaded_grid").ok());
  const absl::Status unknown =
      store_->CheckUse(std::string(64, 'e'), alice_, "spec.grid.uploaded_grid");
  EXPECT_TRUE(absl::IsNotFound(unknown)) << unknown;
  EXPECT_THAT(unknown.message(), HasSubstr("spec.grid.uploaded_grid"));
  EXPECT_TRUE(absl::IsInvalidArgument(
      store_->CheckUse("abc", alice_, "spec.grid.uploaded_grid")));
  // The admin role deletes for every owner.
  auto removed = store_->Delete(sha, root_);
  ASSERT_TRUE(removed.ok());
  EXPECT_TRUE(*removed);
}

}  // namespace
}  // namespace dynderiv::server
