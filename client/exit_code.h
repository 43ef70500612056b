#ifndef DYNDERIV_CLIENT_EXIT_CODE_H_
#define DYNDERIV_CLIENT_EXIT_CODE_H_

#include "absl/status/status.h"

namespace dynderiv::client {

// The local commands' exit codes: 0 success, 2 bad input (a flag, a file
// or a field the user can fix, a case past a limit), 1 anything else.
inline int ExitCodeFor(const absl::Status& status) {
  if (status.ok()) return 0;
  return absl::IsInvalidArgument(status) || absl::IsNotFound(status) ||
                 absl::IsResourceExhausted(status)
             ? 2
             : 1;
}

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_EXIT_CODE_H_
