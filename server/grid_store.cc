#include "server/grid_store.h"

#include <filesystem>
#include <utility>

#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "server/store_time.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

bool IsAdmin(const Principal& who) { return who.role == Role::kAdmin; }

std::string GridFile(const std::string& dir, const std::string& sha256,
                     v1::GridFormat format) {
  return spec::UploadedGridFile(dir, sha256, format == v1::CGNS);
}

// Unfinished cases whose spec names the grid: a queued case is built from
// the file when it starts after a restart, so the file must stay.
absl::StatusOr<std::vector<int64_t>> CasesUsing(Database& db,
                                                const std::string& sha256) {
  ASSIGN_OR_RETURN(auto stmt,
                   db.Prepare("SELECT id, spec FROM cases WHERE state IN "
                              "(?, ?) ORDER BY id"));
  stmt->Bind(1, int64_t{v1::QUEUED}).Bind(2, int64_t{v1::RUNNING});
  std::vector<int64_t> ids;
  for (;;) {
    ASSIGN_OR_RETURN(bool row, stmt->Step());
    if (!row) break;
    v1::CaseSpec spec;
    const std::string bytes = stmt->Blob(1);
    if (spec.ParseFromString(bytes) && spec.grid().uploaded_grid() == sha256) {
      ids.push_back(stmt->Int(0));
    }
  }
  return ids;
}

}  // namespace

absl::StatusOr<v1::Grid> GridStore::Read(Database& db,
                                         const std::string& sha256,
                                         const Principal& who) {
  ASSIGN_OR_RETURN(auto grid_row,
                   db.Prepare("SELECT format, size_bytes, blocks, cells, "
                              "upload_time FROM grids WHERE sha256 = ?"));
  grid_row->Bind(1, sha256);
  ASSIGN_OR_RETURN(bool found, grid_row->Step());
  if (!found) {
    return absl::NotFoundError(
        absl::StrCat("no grid with SHA-256 ", sha256, " is stored"));
  }
  v1::Grid g;
  g.set_sha256(sha256);
  g.set_format(static_cast<v1::GridFormat>(grid_row->Int(0)));
  g.set_size_bytes(static_cast<uint64_t>(grid_row->Int(1)));
  g.set_blocks(static_cast<uint32_t>(grid_row->Int(2)));
  g.set_cells(static_cast<uint64_t>(grid_row->Int(3)));
  *g.mutable_upload_time() = ToTimestamp(grid_row->Double(4));
  ASSIGN_OR_RETURN(auto owners,
                   db.Prepare("SELECT owner, name, upload_time FROM "
                              "grid_owners WHERE sha256 = ? ORDER BY "
                              "upload_time, owner"));
  owners->Bind(1, sha256);
  bool owned = false;
  for (;;) {
    ASSIGN_OR_RETURN(bool row, owners->Step());
    if (!row) break;
    const std::string owner = owners->Text(0);
    if (owner == who.name) {
      owned = true;
      g.set_name(owners->Text(1));
      *g.mutable_upload_time() = ToTimestamp(owners->Double(2));
    }
    if (IsAdmin(who)) {
      if (g.name().empty()) g.set_name(owners->Text(1));
      g.add_owners(owner);
    }
  }
  if (!owned && !IsAdmin(who)) {
    return absl::PermissionDeniedError(
        absl::StrCat("grid ", sha256,
                     " belongs to another user; reading, deleting or "
                     "running it needs the admin role"));
  }
  if (!IsAdmin(who)) g.add_owners(who.name);
  return g;
}

absl::StatusOr<v1::Grid> GridStore::Add(const CheckedGridFile& file,
                                        const Principal& who) {
  const v1::UploadGridRequest::Header& h = file.header;
  const std::string path = GridFile(dir_, h.sha256(), h.format());
  std::lock_guard<std::mutex> lock(files_mu_);
  std::error_code ec;
  const bool had_file = fs::exists(path, ec);
  if (had_file) {
    fs::remove(file.temp_path, ec);
  } else {
    fs::rename(file.temp_path, path, ec);
    if (ec) {
      fs::remove(file.temp_path, ec);
      return absl::InternalError(
          absl::StrCat("cannot store the grid as ", path, ": ", ec.message()));
    }
  }
  bool existing = false;
  const double now = NowSeconds();
  absl::Status written = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto insert,
                     db.Prepare("INSERT OR IGNORE INTO grids (sha256, format, "
                                "size_bytes, blocks, cells, upload_time) "
                                "VALUES (?, ?, ?, ?, ?, ?)"));
    insert->Bind(1, h.sha256())
        .Bind(2, int64_t{h.format()})
        .Bind(3, static_cast<int64_t>(h.size_bytes()))
        .Bind(4, int64_t{file.blocks})
        .Bind(5, static_cast<int64_t>(file.cells))
        .Bind(6, now);
    RETURN_IF_ERROR(insert->Run());
    existing = db.Changes() == 0;
    // A second upload by the same owner renames it, keeping its time.
    ASSIGN_OR_RETURN(auto owner,
                     db.Prepare("INSERT INTO grid_owners (sha256, owner, name, "
                                "upload_time) VALUES (?, ?, ?, ?) ON CONFLICT "
                                "(sha256, owner) DO UPDATE SET name = "
                                "excluded.name"));
    owner->Bind(1, h.sha256()).Bind(2, who.name).Bind(3, h.name()).Bind(4, now);
    return owner->Run();
  });
  if (!written.ok()) {
    if (!had_file) fs::remove(path, ec);
    return written;
  }
  v1::Grid g;
  RETURN_IF_ERROR(pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(g, Read(db, h.sha256(), who));
    return absl::OkStatus();
  }));
  g.set_existing(existing);
  return g;
}

absl::StatusOr<v1::Grid> GridStore::Get(const std::string& sha256,
                                        const Principal& who) {
  if (!spec::IsSha256Hex(sha256)) {
    return InvalidField("sha256",
                        absl::StrCat("\"", sha256.substr(0, 80), "\""),
                        "must be 64 lower-case hex digits");
  }
  v1::Grid g;
  RETURN_IF_ERROR(pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(g, Read(db, sha256, who));
    return absl::OkStatus();
  }));
  return g;
}

absl::StatusOr<std::vector<v1::Grid>> GridStore::List(const Principal& who) {
  std::vector<v1::Grid> grids;
  RETURN_IF_ERROR(pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(
        auto stmt,
        db.Prepare(IsAdmin(who)
                       ? "SELECT sha256 FROM grids ORDER BY upload_time DESC, "
                         "sha256"
                       : "SELECT sha256 FROM grid_owners WHERE owner = ? "
                         "ORDER BY upload_time DESC, sha256"));
    if (!IsAdmin(who)) stmt->Bind(1, who.name);
    std::vector<std::string> hashes;
    for (;;) {
      ASSIGN_OR_RETURN(bool row, stmt->Step());
      if (!row) break;
      hashes.push_back(stmt->Text(0));
    }
    for (const std::string& sha : hashes) {
      ASSIGN_OR_RETURN(auto g, Read(db, sha, who));
      grids.push_back(std::move(g));
    }
    return absl::OkStatus();
  }));
  return grids;
}

absl::StatusOr<bool> GridStore::Delete(const std::string& sha256,
                                       const Principal& who) {
  if (!spec::IsSha256Hex(sha256)) {
    return InvalidField("sha256",
                        absl::StrCat("\"", sha256.substr(0, 80), "\""),
                        "must be 64 lower-case hex digits");
  }
  std::lock_guard<std::mutex> lock(files_mu_);
  bool removed = false;
  v1::GridFormat format = v1::GRID_FORMAT_UNSPECIFIED;
  RETURN_IF_ERROR(pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto g, Read(db, sha256, who));
    format = g.format();
    ASSIGN_OR_RETURN(auto users, CasesUsing(db, sha256));
    if (!users.empty()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "grid ", sha256, " is used by ", users.size(),
          " queued or running case(s), the first ", FormatCaseId(users.front()),
          "; cancel them or let them finish first"));
    }
    ASSIGN_OR_RETURN(
        auto drop,
        db.Prepare(IsAdmin(who)
                       ? "DELETE FROM grid_owners WHERE sha256 = ?"
                       : "DELETE FROM grid_owners WHERE sha256 = ? AND "
                         "owner = ?"));
    drop->Bind(1, sha256);
    if (!IsAdmin(who)) drop->Bind(2, who.name);
    RETURN_IF_ERROR(drop->Run());
    ASSIGN_OR_RETURN(auto left,
                     db.Prepare("SELECT COUNT(*) FROM grid_owners WHERE "
                                "sha256 = ?"));
    left->Bind(1, sha256);
    RETURN_IF_ERROR(left->Step().status());
    if (left->Int(0) > 0) return absl::OkStatus();
    ASSIGN_OR_RETURN(auto gone,
                     db.Prepare("DELETE FROM grids WHERE sha256 = ?"));
    gone->Bind(1, sha256);
    RETURN_IF_ERROR(gone->Run());
    removed = true;
    return absl::OkStatus();
  }));
  // After the commit: a crash between the two leaves a file no row names,
  // which the next upload of the same bytes takes over.
  if (removed) {
    std::error_code ec;
    fs::remove(GridFile(dir_, sha256, format), ec);
  }
  return removed;
}

absl::Status GridStore::CheckUse(const std::string& sha256,
                                 const Principal& who,
                                 const std::string& field) {
  if (!spec::IsSha256Hex(sha256)) {
    return InvalidField(field, absl::StrCat("\"", sha256.substr(0, 80), "\""),
                        "must be the SHA-256 of an uploaded grid, 64 "
                        "lower-case hex digits");
  }
  auto g = Get(sha256, who);
  if (g.ok()) return absl::OkStatus();
  return absl::Status(
      g.status().code(),
      absl::StrCat(field, " = ", sha256, ": ", g.status().message(),
                   absl::IsNotFound(g.status())
                       ? " (upload it with `dynderiv submit --grid FILE`)"
                       : ""));
}

}  // namespace dynderiv::server
