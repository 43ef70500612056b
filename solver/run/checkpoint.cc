#include "solver/run/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "solver/numerics/fnv1a.h"
#include "solver/status/status_macros.h"

namespace dynderiv::run {
namespace {

constexpr char kMagic[8] = {'D', 'Y', 'N', 'D', 'C', 'K', 'P', '\n'};
constexpr uint32_t kVersion = 1;

using numerics::Fnv1a;

class Writer {
 public:
  template <typename T>
  void Put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void Put(const std::vector<double>& v) {
    Put<uint64_t>(v.size());
    if (v.empty()) return;  // data() may be null
    out_.append(reinterpret_cast<const char*>(v.data()),
                v.size() * sizeof(double));
  }
  void Put(const std::string& s) {
    Put<uint64_t>(s.size());
    out_.append(s);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  bool Get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (in_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool Get(std::vector<double>& v) {
    uint64_t n = 0;
    if (!Get(n) || n > (in_.size() - pos_) / sizeof(double)) return false;
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), in_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
    return true;
  }
  bool Get(std::string& s) {
    uint64_t n = 0;
    if (!Get(n) || n > in_.size() - pos_) return false;
    s.assign(in_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  bool AtEnd() const { return pos_ == in_.size(); }

 private:
  const std::string& in_;
  size_t pos_ = 0;
};

absl::Status Errno(const std::string& what, const std::string& path) {
  return absl::InternalError(
      absl::StrCat(path, ": ", what, ": ", std::strerror(errno)));
}

absl::Status WriteAndSync(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return Errno("cannot create", path);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const absl::Status s = Errno("write failed", path);
      ::close(fd);
      return s;
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0) {
    const absl::Status s = Errno("fsync failed", path);
    ::close(fd);
    return s;
  }
  if (::close(fd) != 0) return Errno("close failed", path);
  return absl::OkStatus();
}

}  // namespace

absl::Status WriteCheckpoint(const std::string& path,
                             const CheckpointState& s) {
  Writer w;
  w.bytes().append(kMagic, sizeof(kMagic));
  w.Put(kVersion);
  w.Put(s.spec_fingerprint);
  w.Put(s.cells);
  w.Put(s.step);
  w.Put(s.u);
  w.Put(s.u_n);
  w.Put(s.u_nm1);
  w.Put(s.last_dt);
  w.Put(s.stepper_steps);
  w.Put(uint8_t{s.has_oscillator});
  const auto& o = s.oscillator;
  for (double v : {o.t, o.theta_n, o.rate_n, o.acceleration_n, o.theta_nm1,
                   o.rate_nm1, o.moment_n, o.last_dt}) {
    w.Put(v);
  }
  w.Put(o.steps);
  w.Put(s.cycles_identified);
  w.Put(s.last_values);
  w.Put(uint8_t{s.converged});
  w.Put(s.time);
  w.Put<uint64_t>(s.channel_names.size());
  for (size_t c = 0; c < s.channel_names.size(); ++c) {
    w.Put(s.channel_names[c]);
    w.Put(s.channels[c]);
  }
  w.Put(Fnv1a(w.bytes().data(), w.bytes().size()));

  const std::string tmp = path + ".tmp";
  RETURN_IF_ERROR(WriteAndSync(tmp, w.bytes()));
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return Errno("rename failed", path);
  }
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return absl::OkStatus();
}

absl::StatusOr<CheckpointState> ReadCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(absl::StrCat(path, ": no checkpoint to resume"));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  auto damaged = [&](const std::string& why) {
    return absl::DataLossError(
        absl::StrCat(path, ": not a usable checkpoint (", why, ")"));
  };
  if (bytes.size() < sizeof(kMagic) + sizeof(uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    return damaged("not a dynderiv checkpoint");
  }
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof(stored),
              sizeof(stored));
  const std::string body = bytes.substr(0, bytes.size() - sizeof(stored));
  if (Fnv1a(body.data(), body.size()) != stored) {
    return damaged("checksum mismatch: truncated or corrupt");
  }
  const std::string payload = body.substr(sizeof(kMagic));
  Reader r(payload);
  CheckpointState s;
  uint32_t version = 0;
  uint8_t has_oscillator = 0, converged = 0;
  uint64_t channels = 0;
  if (!r.Get(version)) return damaged("truncated");
  if (version != kVersion) {
    return damaged(
        absl::StrCat("format version ", version, ", expected ", kVersion));
  }
  bool ok = r.Get(s.spec_fingerprint) && r.Get(s.cells) && r.Get(s.step) &&
            r.Get(s.u) && r.Get(s.u_n) && r.Get(s.u_nm1) && r.Get(s.last_dt) &&
            r.Get(s.stepper_steps) && r.Get(has_oscillator) &&
            r.Get(s.oscillator.t) && r.Get(s.oscillator.theta_n) &&
            r.Get(s.oscillator.rate_n) && r.Get(s.oscillator.acceleration_n) &&
            r.Get(s.oscillator.theta_nm1) && r.Get(s.oscillator.rate_nm1) &&
            r.Get(s.oscillator.moment_n) && r.Get(s.oscillator.last_dt) &&
            r.Get(s.oscillator.steps) && r.Get(s.cycles_identified) &&
            r.Get(s.last_values) && r.Get(converged) && r.Get(s.time) &&
            r.Get(channels);
  if (!ok || channels > 1000) return damaged("truncated");
  s.has_oscillator = has_oscillator != 0;
  s.converged = converged != 0;
  s.channel_names.resize(channels);
  s.channels.resize(channels);
  for (uint64_t c = 0; c < channels; ++c) {
    if (!r.Get(s.channel_names[c]) || !r.Get(s.channels[c]) ||
        s.channels[c].size() != s.time.size()) {
      return damaged("truncated history");
    }
  }
  if (!r.AtEnd()) return damaged("trailing bytes");
  return s;
}

}  // namespace dynderiv::run
