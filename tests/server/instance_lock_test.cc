#include "server/instance_lock.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

struct Paths {
  std::string db, data_dir;
};

Paths FreshPaths(const std::string& name) {
  const auto root =
      std::filesystem::temp_directory_path() / ("instance_lock_test_" + name);
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "data");
  return {(root / "dynderiv.db").string(), (root / "data").string()};
}

TEST(InstanceLockTest, ASecondDaemonOnTheSameStoreIsRefusedByName) {
  const Paths p = FreshPaths("second");
  auto first = InstanceLock::Acquire(p.db, p.data_dir);
  ASSERT_TRUE(first.ok()) << first.status();
  auto second = InstanceLock::Acquire(p.db, p.data_dir);
  ASSERT_FALSE(second.ok());
  EXPECT_TRUE(absl::IsFailedPrecondition(second.status()));
  EXPECT_THAT(second.status().message(), HasSubstr(p.db));
  EXPECT_THAT(second.status().message(),
              HasSubstr("pid " + std::to_string(::getpid())));
  // Another database in the same data directory is refused too: the
  // checkpoints there would be shared.
  auto same_dir = InstanceLock::Acquire(p.db + "-other", p.data_dir);
  ASSERT_FALSE(same_dir.ok());
  EXPECT_THAT(same_dir.status().message(), HasSubstr(p.data_dir));
}

TEST(InstanceLockTest, ReleasedWhenTheHolderGoes) {
  const Paths p = FreshPaths("released");
  {
    auto first = InstanceLock::Acquire(p.db, p.data_dir);
    ASSERT_TRUE(first.ok()) << first.status();
  }
  EXPECT_TRUE(InstanceLock::Acquire(p.db, p.data_dir).ok());
}

TEST(InstanceLockTest, AKilledHolderLeavesNoStaleLock) {
  const Paths p = FreshPaths("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto lock = InstanceLock::Acquire(p.db, p.data_dir);
    const char byte = lock.ok() ? 'y' : 'n';
    (void)::write(ready[1], &byte, 1);
    ::pause();
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ASSERT_EQ(byte, 'y');
  auto held = InstanceLock::Acquire(p.db, p.data_dir);
  ASSERT_FALSE(held.ok());
  EXPECT_THAT(held.status().message(),
              HasSubstr("pid " + std::to_string(child)));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(InstanceLock::Acquire(p.db, p.data_dir).ok());
  ::close(ready[0]);
  ::close(ready[1]);
}

}  // namespace
}  // namespace dynderiv::server
