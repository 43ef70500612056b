#ifndef DYNDERIV_SERVER_SERVER_LOG_H_
#define DYNDERIV_SERVER_SERVER_LOG_H_

#include <sstream>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::server {

// The daemon's log: one line per record on stderr, "2026-12-14T18:00:00Z
// INFO message", records below the configured level dropped. (Debian's
// abseil predates absl/log.) Token values must never be passed here.
enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

absl::StatusOr<LogLevel> ParseLogLevel(absl::string_view text);
void SetLogLevel(LogLevel level);
bool LogEnabled(LogLevel level);
void WriteLog(LogLevel level, const std::string& message);

template <typename... Parts>
void Log(LogLevel level, const Parts&... parts) {
  if (!LogEnabled(level)) return;
  std::ostringstream line;
  (line << ... << parts);
  WriteLog(level, line.str());
}
template <typename... Parts>
void LogDebug(const Parts&... parts) {
  Log(LogLevel::kDebug, parts...);
}
template <typename... Parts>
void LogInfo(const Parts&... parts) {
  Log(LogLevel::kInfo, parts...);
}
template <typename... Parts>
void LogWarning(const Parts&... parts) {
  Log(LogLevel::kWarning, parts...);
}
template <typename... Parts>
void LogError(const Parts&... parts) {
  Log(LogLevel::kError, parts...);
}

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SERVER_LOG_H_
