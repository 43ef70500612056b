#ifndef DYNDERIV_TESTS_SERVER_SERVER_TEST_SUPPORT_H_
#define DYNDERIV_TESTS_SERVER_SERVER_TEST_SUPPORT_H_

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "solver/spec/case_file.h"

namespace dynderiv::server::test {

// cases/demo.json, the case most daemon tests submit.
inline v1::CaseSpec DemoSpec() {
  auto spec = spec::ReadCaseFile(DYNDERIV_SOURCE_DIR "/cases/demo.json");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return *spec;
}

// A database path of the running test's own, with no file (nor WAL) left
// from an earlier run.
inline std::filesystem::path FreshDatabasePath(const std::string& prefix) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      (prefix +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path.string() + suffix);
  }
  return path;
}

}  // namespace dynderiv::server::test

#endif  // DYNDERIV_TESTS_SERVER_SERVER_TEST_SUPPORT_H_
