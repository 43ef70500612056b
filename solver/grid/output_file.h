#ifndef DYNDERIV_SOLVER_GRID_OUTPUT_FILE_H_
#define DYNDERIV_SOLVER_GRID_OUTPUT_FILE_H_

#include <cstdio>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace dynderiv::grid {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using OutputFile = std::unique_ptr<std::FILE, FileCloser>;

// PERMISSION_DENIED naming the path and the system's reason on failure.
absl::StatusOr<OutputFile> OpenForWriting(const std::string& path, bool binary);

// Closes the file; INTERNAL when any write or the close failed (disk full),
// so a truncated file is never reported as written.
absl::Status CloseChecked(OutputFile file, const std::string& path);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_OUTPUT_FILE_H_
