#ifndef DYNDERIV_SERVER_STORE_TIME_H_
#define DYNDERIV_SERVER_STORE_TIME_H_

#include <google/protobuf/timestamp.pb.h>
#include <google/protobuf/util/time_util.h>

#include <chrono>
#include <cstdint>

namespace dynderiv::server {

// The store keeps times as Unix seconds (REAL columns).
inline double NowSeconds() {
  return std::chrono::duration<double>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

inline google::protobuf::Timestamp ToTimestamp(double seconds) {
  return google::protobuf::util::TimeUtil::NanosecondsToTimestamp(
      static_cast<int64_t>(seconds * 1e9));
}

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_STORE_TIME_H_
