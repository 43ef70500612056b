#include "tests/support/cli_run.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace dynderiv::testing {

std::filesystem::path Scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() /
         (std::string("dynderiv_") + info->name() + "_" + name);
}

CliRun RunCli(const std::string& cli, const std::string& args) {
  const std::string out = Scratch("out.txt").string();
  const std::string err = Scratch("err.txt").string();
  const std::string command = cli + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream o(out), e(err);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

}  // namespace dynderiv::testing
