#include "server/instance_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

namespace dynderiv::server {
namespace {

std::string HolderOf(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
  int pid = 0;
  if (n > 0 && absl::SimpleAtoi(
                   absl::StripAsciiWhitespace(std::string(text, n)), &pid)) {
    return absl::StrCat("pid ", pid);
  }
  return "a process";
}

// Locks `path` (creating it) and writes this process's pid into it.
absl::StatusOr<int> LockFile(const std::string& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::InternalError(absl::StrCat("cannot open the lock file ", path,
                                            ": ", std::strerror(errno)));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = HolderOf(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      return absl::FailedPreconditionError(absl::StrCat(
          what, " is in use by another dynderivd (", holder, ", lock ", path,
          "): stop that one first, or give this one its own db and "
          "data_dir"));
    }
    return absl::InternalError(
        absl::StrCat("cannot lock ", path, ": ", std::strerror(error)));
  }
  const std::string pid = absl::StrCat(::getpid(), "\n");
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) !=
                                     static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; only the message is poorer.
  }
  return fd;
}

}  // namespace

absl::StatusOr<InstanceLock> InstanceLock::Acquire(
    const std::string& db_path, const std::string& data_dir) {
  InstanceLock lock;
  for (const auto& [path, what] :
       {std::pair{db_path + ".lock", "the database " + db_path},
        std::pair{data_dir + "/dynderivd.lock",
                  "the data directory " + data_dir}}) {
    absl::StatusOr<int> fd = LockFile(path, what);
    if (!fd.ok()) return fd.status();  // ~InstanceLock releases the others
    lock.fds_.push_back(*fd);
  }
  return lock;
}

InstanceLock::InstanceLock(InstanceLock&& other) noexcept
    : fds_(std::move(other.fds_)) {
  other.fds_.clear();
}

InstanceLock& InstanceLock::operator=(InstanceLock&& other) noexcept {
  if (this != &other) {
    for (int fd : fds_) ::close(fd);
    fds_ = std::move(other.fds_);
    other.fds_.clear();
  }
  return *this;
}

InstanceLock::~InstanceLock() {
  for (int fd : fds_) ::close(fd);
}

}  // namespace dynderiv::server
