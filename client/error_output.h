#ifndef DYNDERIV_CLIENT_ERROR_OUTPUT_H_
#define DYNDERIV_CLIENT_ERROR_OUTPUT_H_

#include <ostream>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "solver/status/field_violation.h"

namespace dynderiv::client {

// "dynderiv <command>: error: <where>: <message>", and for a status with
// several field violations one line per field below it:
//   dynderiv run: error: case.json: 3 fields are invalid
//     flow.mach = -2: must be in (0, 20]
//     …
inline void PrintError(std::ostream& err, absl::string_view command,
                       absl::string_view where, const absl::Status& status) {
  err << "dynderiv " << command << ": error: ";
  if (!where.empty()) err << where << ": ";
  const auto violations = FieldViolationsOf(status);
  if (violations.size() < 2) {
    err << status.message() << "\n";
    return;
  }
  err << violations.size() << " fields are invalid\n";
  for (const FieldViolation& v : violations) {
    err << "  " << v.path;
    if (!v.value.empty()) err << " = " << v.value;
    err << ": " << v.allowed << "\n";
  }
}

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_ERROR_OUTPUT_H_
