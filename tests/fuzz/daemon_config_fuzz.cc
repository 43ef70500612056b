// The daemon's JSON config file through LoadDaemonConfig and
// ValidateDaemonConfig. Invariants: an error names something (the file and
// the key), and a config that loads and validates keeps its limits inside
// the ranges the daemon relies on.
#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/strings/match.h"
#include "server/daemon_config.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dynderiv;
  if (size > 64 * 1024) return 0;
  const std::string path =
      fuzz::WriteInputFile("daemon_config_fuzz", data, size);
  absl::StatusOr<server::DaemonConfig> config = server::LoadDaemonConfig(path);
  if (!config.ok()) {
    FUZZ_CHECK(absl::StrContains(config.status().message(), path) ||
                   absl::IsNotFound(config.status()),
               std::string(config.status().message()).c_str());
    return 0;
  }
  if (!server::ValidateDaemonConfig(*config).ok()) return 0;
  FUZZ_CHECK(config->workers >= 1, "a valid config with no workers");
  FUZZ_CHECK(config->max_request_bytes > 0, "a valid request limit <= 0");
  return 0;
}
