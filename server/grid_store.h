#ifndef DYNDERIV_SERVER_GRID_STORE_H_
#define DYNDERIV_SERVER_GRID_STORE_H_

#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"
#include "server/connection_pool.h"
#include "server/grid_upload.h"
#include "server/token_auth.h"

namespace dynderiv::server {

// The uploaded grids: each file once in `dir` under its SHA-256
// (spec::UploadedGridFile), with the grids and grid_owners tables saying
// who holds it and under what name. Content is the identity: the same
// bytes uploaded by two users are one file with two owners, and a case
// spec names a grid by its hash (grid.uploaded_grid), so the spec's hash,
// and with it the daemon's deduplication, covers the grid's content.
//
// A grid is visible to its owners and to the admin role only: anyone else
// gets PERMISSION_DENIED naming the grid, whether reading, deleting or
// submitting a case that names it.
class GridStore {
 public:
  GridStore(ConnectionPool& pool, std::string dir)
      : pool_(pool), dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }

  // Moves the checked file into place (or drops it where the content is
  // stored already) and records `who` as an owner under header.name.
  absl::StatusOr<v1::Grid> Add(const CheckedGridFile& file,
                               const Principal& who);
  // NOT_FOUND for a hash nothing is stored under; PERMISSION_DENIED for a
  // grid `who` does not own (without the admin role).
  absl::StatusOr<v1::Grid> Get(const std::string& sha256, const Principal& who);
  // Newest first: the caller's, or every grid for the admin role.
  absl::StatusOr<std::vector<v1::Grid>> List(const Principal& who);
  // Drops `who`'s ownership (every owner's for the admin role) and the
  // file with its last owner; returns whether the file went. Errors as
  // Get, and FAILED_PRECONDITION naming a queued or running case that
  // uses the grid.
  absl::StatusOr<bool> Delete(const std::string& sha256, const Principal& who);
  // Whether `who` may run a case on the grid, as `field` names it:
  // INVALID_ARGUMENT for a malformed hash, NOT_FOUND, PERMISSION_DENIED.
  absl::Status CheckUse(const std::string& sha256, const Principal& who,
                        const std::string& field);

 private:
  // The grid as `who` may see it; NOT_FOUND / PERMISSION_DENIED.
  absl::StatusOr<v1::Grid> Read(Database& db, const std::string& sha256,
                                const Principal& who);

  ConnectionPool& pool_;
  const std::string dir_;
  // Adding and deleting move files beside their rows: one at a time.
  std::mutex files_mu_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_GRID_STORE_H_
