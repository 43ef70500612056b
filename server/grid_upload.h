#ifndef DYNDERIV_SERVER_GRID_UPLOAD_H_
#define DYNDERIV_SERVER_GRID_UPLOAD_H_

#include <openssl/evp.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "dynderiv/v1/service.pb.h"

namespace dynderiv::server {

// What an upload may be.
struct GridUploadLimits {
  int64_t max_bytes = 256 << 20;
  int64_t max_cells = 2'000'000;
};

// A grid file received, checked and waiting in its temporary file for
// GridStore::Add, which moves it into place.
struct CheckedGridFile {
  std::string temp_path;
  v1::UploadGridRequest::Header header;
  uint32_t blocks = 0;
  uint64_t cells = 0;
};

// One UploadGrid stream as it arrives: the header checked before any byte
// is written, the bytes appended to a temporary file in the store's
// directory and hashed as they come, and at the end the size, the hash and
// the file itself (it must load as its format, within the cell limit)
// checked before anything is kept. Whatever ends the upload short (an
// error, a cancelled or truncated stream) removes the temporary file, so a
// refused upload stores nothing.
class GridUpload {
 public:
  // INVALID_ARGUMENT naming the header's bad fields (name, format,
  // size_bytes, sha256); RESOURCE_EXHAUSTED for size_bytes past
  // limits.max_bytes; INTERNAL when `dir` cannot take the file.
  static absl::StatusOr<std::unique_ptr<GridUpload>> Begin(
      const v1::UploadGridRequest::Header& header, const std::string& dir,
      const GridUploadLimits& limits);
  ~GridUpload();
  GridUpload(const GridUpload&) = delete;
  GridUpload& operator=(const GridUpload&) = delete;

  // INVALID_ARGUMENT once the bytes pass header.size_bytes.
  absl::Status Append(absl::string_view bytes);
  // REQUIRES: called once, after the last Append. INVALID_ARGUMENT for a
  // truncated file (fewer bytes than size_bytes), a hash that differs from
  // header.sha256, or a file that does not load as header.format;
  // RESOURCE_EXHAUSTED past limits.max_cells. On success the caller owns
  // the temporary file (GridStore::Add takes it).
  absl::StatusOr<CheckedGridFile> Finish();

 private:
  GridUpload(v1::UploadGridRequest::Header header, std::string temp_path,
             GridUploadLimits limits);

  const v1::UploadGridRequest::Header header_;
  const std::string temp_path_;
  const GridUploadLimits limits_;
  std::ofstream out_;
  EVP_MD_CTX* hash_ = nullptr;
  uint64_t received_ = 0;
  bool kept_ = false;
};

// Reads a stored or uploaded grid file as `format` to count its blocks and
// cells: INVALID_ARGUMENT naming `field` for a file that does not load,
// RESOURCE_EXHAUSTED past max_cells.
absl::Status CountGridCells(const std::string& path, v1::GridFormat format,
                            int64_t max_cells, const std::string& field,
                            uint32_t* blocks, uint64_t* cells);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_GRID_UPLOAD_H_
