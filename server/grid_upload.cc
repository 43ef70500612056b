#include "server/grid_upload.h"

#include <filesystem>
#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "server/request_checks.h"
#include "server/token_digest.h"
#include "solver/grid/cgns_file.h"
#include "solver/grid/plot3d.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

// Points bound what a reader allocates before the cells can be counted.
int64_t MaxPoints(int64_t max_cells) { return 2 * max_cells + 1'000'000; }

}  // namespace

absl::Status CountGridCells(const std::string& path, v1::GridFormat format,
                            int64_t max_cells, const std::string& field,
                            uint32_t* blocks, uint64_t* cells) {
  absl::StatusOr<std::vector<grid::StructuredBlock>> read;
  if (format == v1::CGNS) {
    auto cgns = grid::ReadCgnsGrid(path, MaxPoints(max_cells));
    if (cgns.ok()) {
      read = std::move(cgns->grid.blocks);
    } else {
      read = cgns.status();
    }
  } else {
    read = grid::ReadPlot3d(path, MaxPoints(max_cells));
  }
  const char* what = format == v1::CGNS ? "CGNS" : "Plot3D";
  if (!read.ok()) {
    if (absl::IsResourceExhausted(read.status())) {
      return absl::ResourceExhaustedError(absl::StrCat(
          field, ": the ", what, " grid has more points than ",
          "this daemon's limit of ", max_cells, " cells per case allows"));
    }
    // The reader names the temporary file; the user knows the upload.
    return InvalidField(field, v1::GridFormat_Name(format),
                        absl::StrCat("the file does not load as a ", what,
                                     " grid: ", read.status().message()));
  }
  int64_t total = 0;
  for (const grid::StructuredBlock& b : *read) total += b.CellCount();
  if (total > max_cells) {
    return absl::ResourceExhaustedError(absl::StrCat(
        field, ": the grid has ", total, " cells; this daemon runs at most ",
        max_cells, " per case"));
  }
  *blocks = static_cast<uint32_t>(read->size());
  *cells = static_cast<uint64_t>(total);
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<GridUpload>> GridUpload::Begin(
    const v1::UploadGridRequest::Header& header, const std::string& dir,
    const GridUploadLimits& limits) {
  FieldViolationList violations;
  CheckLabel(header.name(), "header.name", 128, violations);
  if (header.format() != v1::CGNS && header.format() != v1::PLOT3D) {
    violations.Add("header.format", v1::GridFormat_Name(header.format()),
                   "must be CGNS or PLOT3D");
  }
  if (header.size_bytes() == 0) {
    violations.Add("header.size_bytes", "0",
                   "must be the file's size in bytes, at least 1");
  }
  if (!spec::IsSha256Hex(header.sha256())) {
    violations.Add("header.sha256",
                   absl::StrCat("\"", header.sha256().substr(0, 80), "\""),
                   "must be the SHA-256 of the whole file, 64 lower-case hex "
                   "digits");
  }
  if (!violations.empty()) return violations.ToStatus();
  if (header.size_bytes() > static_cast<uint64_t>(limits.max_bytes)) {
    return absl::ResourceExhaustedError(
        absl::StrCat("header.size_bytes = ", header.size_bytes(),
                     ": this daemon takes grid files of at most ",
                     limits.max_bytes, " bytes (limits.max_grid_bytes)"));
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    return absl::InternalError(
        absl::StrCat("cannot create ", dir, ": ", ec.message()));
  }
  // A random name: uploads of one file at once never share a temporary.
  const std::string temp =
      (fs::path(dir) / absl::StrCat(".upload-", NewSecretToken().substr(0, 16)))
          .string();
  std::unique_ptr<GridUpload> upload(new GridUpload(header, temp, limits));
  if (!upload->out_ || upload->hash_ == nullptr ||
      EVP_DigestInit_ex(upload->hash_, EVP_sha256(), nullptr) != 1) {
    return absl::InternalError(absl::StrCat("cannot write ", temp));
  }
  return upload;
}

GridUpload::GridUpload(v1::UploadGridRequest::Header header,
                       std::string temp_path, GridUploadLimits limits)
    : header_(std::move(header)),
      temp_path_(std::move(temp_path)),
      limits_(limits),
      out_(temp_path_, std::ios::binary | std::ios::trunc),
      hash_(EVP_MD_CTX_new()) {}

GridUpload::~GridUpload() {
  EVP_MD_CTX_free(hash_);
  out_.close();
  if (!kept_) {
    std::error_code ec;
    fs::remove(temp_path_, ec);
  }
}

absl::Status GridUpload::Append(absl::string_view bytes) {
  received_ += bytes.size();
  if (received_ > header_.size_bytes()) {
    return InvalidField("header.size_bytes", absl::StrCat(header_.size_bytes()),
                        absl::StrCat("the stream carries more bytes (at least ",
                                     received_, ") than the header says"));
  }
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_ || EVP_DigestUpdate(hash_, bytes.data(), bytes.size()) != 1) {
    return absl::InternalError(
        absl::StrCat("cannot write the upload to ", temp_path_));
  }
  return absl::OkStatus();
}

absl::StatusOr<CheckedGridFile> GridUpload::Finish() {
  out_.close();
  if (!out_) {
    return absl::InternalError(
        absl::StrCat("cannot write the upload to ", temp_path_));
  }
  if (received_ != header_.size_bytes()) {
    return InvalidField("header.size_bytes", absl::StrCat(header_.size_bytes()),
                        absl::StrCat("the stream ended after ", received_,
                                     " bytes: the upload is truncated"));
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(hash_, digest, &length) != 1) {
    return absl::InternalError("cannot hash the upload (OpenSSL)");
  }
  const std::string sha = absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(digest), length));
  if (sha != header_.sha256()) {
    return InvalidField(
        "header.sha256", header_.sha256(),
        absl::StrCat("the bytes received hash to ", sha,
                     ": the upload was corrupted, or the header names "
                     "another file"));
  }
  CheckedGridFile checked;
  checked.header = header_;
  const absl::Status counted =
      CountGridCells(temp_path_, header_.format(), limits_.max_cells,
                     "header.format", &checked.blocks, &checked.cells);
  if (!counted.ok()) return counted;
  checked.temp_path = temp_path_;
  kept_ = true;
  return checked;
}

}  // namespace dynderiv::server
