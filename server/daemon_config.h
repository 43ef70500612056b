#ifndef DYNDERIV_SERVER_DAEMON_CONFIG_H_
#define DYNDERIV_SERVER_DAEMON_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/case_validation.h"
#include "server/slurm_options.h"

namespace dynderiv::server {

enum class Role { kRead = 1, kSubmit = 2, kAdmin = 3 };
const char* RoleName(Role role);  // "read", "submit", "admin"

struct TokenEntry {
  std::string name;   // who, as logs and Case.owner show it
  std::string token;  // the secret (from "token" or "token_file")
  Role role = Role::kRead;
};

// dynderivd's configuration: the JSON file, then the command line over it.
// deploy/dynderivd.example.json shows every key.
struct DaemonConfig {
  std::string listen = "127.0.0.1:50051";
  std::string http = "127.0.0.1:8080";  // "" serves no HTTP
  // The web report's static files, Chart.js and reference point files.
  std::string web_root = DYNDERIV_WEB_ROOT;
  std::string chart_js = "/usr/share/javascript/chart.js/chart.min.js";
  std::string reference_dir = DYNDERIV_REFERENCE_DIR;
  std::string db = "dynderiv.db";
  std::string data_dir = ".";
  int workers = 1;
  int threads_per_case = 1;
  bool allow_remote = false;
  std::string log_level = "info";
  std::string tls_cert;  // PEM paths; both or neither
  std::string tls_key;
  std::vector<TokenEntry> tokens;  // empty: no authentication (loopback)
  size_t max_queue = 1000;
  CaseLimits limits;
  int64_t max_request_bytes = 4 << 20;
  // Where cases run: "local" (worker threads) or "slurm" (batch jobs on a
  // cluster, with `slurm`'s settings).
  std::string executor = "local";
  SlurmOptions slurm;
};

// Reads the JSON file over the defaults. INVALID_ARGUMENT naming the file
// and the key for an unknown key, a wrong type or a bad value; NOT_FOUND
// for a missing file (or token_file).
absl::StatusOr<DaemonConfig> LoadDaemonConfig(const std::string& path);

// The rules across keys, after flags applied: listening beyond loopback
// needs allow_remote and tokens; TLS needs both files; ranges.
absl::Status ValidateDaemonConfig(const DaemonConfig& config);

// Whether a listen address ("host:port", "[v6]:port", "unix:path") stays
// on this machine.
bool IsLoopbackAddress(const std::string& address);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DAEMON_CONFIG_H_
