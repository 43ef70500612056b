#include "solver/grid/output_file.h"

#include <cerrno>
#include <cstring>

#include "absl/strings/str_format.h"

namespace dynderiv::grid {

absl::StatusOr<OutputFile> OpenForWriting(const std::string& path,
                                          bool binary) {
  OutputFile f(std::fopen(path.c_str(), binary ? "wb" : "w"));
  if (!f) {
    return absl::PermissionDeniedError(absl::StrFormat(
        "%s: cannot open for writing: %s", path, std::strerror(errno)));
  }
  return f;
}

absl::Status CloseChecked(OutputFile file, const std::string& path) {
  const bool failed = std::ferror(file.get()) != 0;
  if (std::fclose(file.release()) != 0 || failed) {
    return absl::InternalError(
        absl::StrFormat("%s: write failed: %s", path, std::strerror(errno)));
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::grid
