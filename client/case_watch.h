#ifndef DYNDERIV_CLIENT_CASE_WATCH_H_
#define DYNDERIV_CLIENT_CASE_WATCH_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "client/server_connection.h"

namespace dynderiv::client {

// Follows a case to its end: a live progress line on stderr (cycle,
// residual, the latest derivative estimate), reconnecting from the last
// event after a dropped connection; then its derivatives on stdout (or,
// with `json`, each event as one JSON line). Exit code by the final state.
int WatchCase(ServerConnection& connection, const std::string& id,
              uint64_t after_sequence, bool json, std::ostream& out,
              std::ostream& err);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_CASE_WATCH_H_
