#ifndef DYNDERIV_SERVER_CASE_ID_H_
#define DYNDERIV_SERVER_CASE_ID_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::server {

// Case ids as users see them: "c-000042" for row 42.
std::string FormatCaseId(int64_t row);

// INVALID_ARGUMENT naming `field` and the value for anything but
// "c-" followed by 1..18 digits.
absl::StatusOr<int64_t> ParseCaseId(absl::string_view text,
                                    absl::string_view field);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_ID_H_
