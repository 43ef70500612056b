#ifndef DYNDERIV_TESTS_SUPPORT_CLI_RUN_H_
#define DYNDERIV_TESTS_SUPPORT_CLI_RUN_H_

#include <filesystem>
#include <string>

namespace dynderiv::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A per-test scratch path (ctest runs the tests of one file in parallel):
// <tmp>/dynderiv_<test name>_<name>.
std::filesystem::path Scratch(const std::string& name);

// Runs `cli args` through the shell and captures its exit code and output.
CliRun RunCli(const std::string& cli, const std::string& args);

}  // namespace dynderiv::testing

#endif  // DYNDERIV_TESTS_SUPPORT_CLI_RUN_H_
