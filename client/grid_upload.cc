#include "client/grid_upload.h"

#include <openssl/evp.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace dynderiv::client {
namespace {

namespace fs = std::filesystem;

constexpr size_t kChunkBytes = 64 << 10;

grpc::Status Unreadable(const std::string& path) {
  return grpc::Status(grpc::StatusCode::NOT_FOUND,
                      absl::StrCat("grid file ", path, ": cannot be read"));
}

// SHA-256 (hex) and size of the file.
grpc::Status HashFile(const std::string& path, std::string* sha256,
                      uint64_t* size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Unreadable(path);
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> hash(
      EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (hash == nullptr ||
      EVP_DigestInit_ex(hash.get(), EVP_sha256(), nullptr) != 1) {
    return grpc::Status(grpc::StatusCode::INTERNAL, "OpenSSL: no SHA-256");
  }
  std::vector<char> buffer(kChunkBytes);
  *size = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<size_t>(in.gcount());
    EVP_DigestUpdate(hash.get(), buffer.data(), n);
    *size += n;
  }
  if (in.bad()) return Unreadable(path);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(hash.get(), digest, &length);
  *sha256 = absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(digest), length));
  return grpc::Status::OK;
}

// The header's name: the file name, with what a label may not hold
// replaced.
std::string LabelOf(const std::string& path) {
  std::string name = fs::path(path).filename().string().substr(0, 128);
  for (char& c : name) {
    const bool allowed =
        absl::ascii_isalnum(c) || absl::StrContains(" _.+-:,()", c);
    if (!allowed) c = '_';
  }
  return name.empty() ? std::string("grid") : name;
}

}  // namespace

v1::GridFormat GuessGridFormat(const std::string& path) {
  if (absl::EndsWithIgnoreCase(path, ".cgns")) return v1::CGNS;
  std::ifstream in(path, std::ios::binary);
  char head[32] = {};
  in.read(head, sizeof(head));
  const absl::string_view start(head, static_cast<size_t>(in.gcount()));
  if (absl::StartsWith(start, "\x89HDF\r\n\x1a\n") ||
      absl::StrContains(start, "ADF Database Version")) {
    return v1::CGNS;
  }
  return v1::PLOT3D;
}

grpc::Status UploadGridFile(ServerConnection& connection,
                            const std::string& path, v1::GridFormat format,
                            v1::Grid* grid) {
  v1::UploadGridRequest header;
  uint64_t size = 0;
  std::string sha256;
  if (grpc::Status s = HashFile(path, &sha256, &size); !s.ok()) return s;
  header.mutable_header()->set_name(LabelOf(path));
  header.mutable_header()->set_format(format);
  header.mutable_header()->set_size_bytes(size);
  header.mutable_header()->set_sha256(sha256);
  std::ifstream in(path, std::ios::binary);
  if (!in) return Unreadable(path);
  // No deadline: a large grid on a slow link takes what it takes.
  auto context = connection.Context(/*deadline=*/false);
  auto writer = connection.stub().UploadGrid(context.get(), grid);
  bool open = writer->Write(header);
  std::vector<char> buffer(kChunkBytes);
  v1::UploadGridRequest chunk;
  while (open && in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<size_t>(in.gcount());
    if (n == 0) break;
    chunk.set_chunk(buffer.data(), n);
    open = writer->Write(chunk);
  }
  // A refusal mid-stream closes it; Finish says why.
  if (open) writer->WritesDone();
  return writer->Finish();
}

grpc::Status UseUploadedGrid(ServerConnection& connection,
                             const std::string& grid_file,
                             const std::string& case_dir, v1::CaseSpec& spec,
                             std::map<std::string, v1::Grid>& uploaded,
                             std::ostream& log) {
  v1::GridSpec& g = *spec.mutable_grid();
  std::string path = grid_file;
  v1::GridFormat format = v1::GRID_FORMAT_UNSPECIFIED;
  if (path.empty()) {
    if (!g.cgns_file().empty()) {
      path = g.cgns_file();
      format = v1::CGNS;
    } else if (!g.plot3d_file().empty()) {
      path = g.plot3d_file();
      format = v1::PLOT3D;
    } else {
      return grpc::Status::OK;
    }
    if (fs::path(path).is_relative()) {
      path = (fs::path(case_dir) / path).string();
    }
  }
  if (format == v1::GRID_FORMAT_UNSPECIFIED) format = GuessGridFormat(path);
  auto it = uploaded.find(path);
  if (it == uploaded.end()) {
    v1::Grid grid;
    if (grpc::Status s = UploadGridFile(connection, path, format, &grid);
        !s.ok()) {
      return grpc::Status(
          s.error_code(),
          absl::StrCat("uploading ", path, ": ", s.error_message()),
          s.error_details());
    }
    log << "grid " << path << ": " << grid.sha256() << " ("
        << v1::GridFormat_Name(grid.format()) << ", " << grid.blocks()
        << " block(s), " << grid.cells() << " cells"
        << (grid.existing() ? ", stored already" : ", uploaded") << ")\n";
    it = uploaded.emplace(path, std::move(grid)).first;
  }
  g.clear_cgns_file();
  g.clear_plot3d_file();
  g.set_uploaded_grid(it->second.sha256());
  return grpc::Status::OK;
}

}  // namespace dynderiv::client
