#ifndef DYNDERIV_SERVER_COMMAND_RUNNER_H_
#define DYNDERIV_SERVER_COMMAND_RUNNER_H_

#include <chrono>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace dynderiv::server {

struct CommandOutput {
  int exit_code = 0;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a program (argv[0], looked up in PATH) without a shell, its output
// captured, and waits for it. NOT_FOUND when it cannot be started,
// DEADLINE_EXCEEDED (after killing it) when it outlives `timeout`; a
// non-zero exit is returned, not an error.
// REQUIRES: !argv.empty().
absl::StatusOr<CommandOutput> RunCommand(const std::vector<std::string>& argv,
                                         std::chrono::milliseconds timeout);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_COMMAND_RUNNER_H_
