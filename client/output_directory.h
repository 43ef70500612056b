#ifndef DYNDERIV_CLIENT_OUTPUT_DIRECTORY_H_
#define DYNDERIV_CLIENT_OUTPUT_DIRECTORY_H_

#include <filesystem>
#include <string>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace dynderiv::client {

// Creates the --out directory (and its parents); INVALID_ARGUMENT naming
// the flag and the system's reason when it cannot be made.
inline absl::Status MakeOutputDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(
      "--out ", dir, ": cannot create the directory: ", ec.message()));
}

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_OUTPUT_DIRECTORY_H_
