#include "server/case_id.h"

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/strip.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {

std::string FormatCaseId(int64_t row) { return absl::StrFormat("c-%06d", row); }

absl::StatusOr<int64_t> ParseCaseId(absl::string_view text,
                                    absl::string_view field) {
  const std::string original(text.substr(0, 64));
  auto invalid = [&] {
    return InvalidField(std::string(field), absl::StrCat("\"", original, "\""),
                        "is not a case id (\"c-\" and digits, e.g. c-000042)");
  };
  if (!absl::ConsumePrefix(&text, "c-") || text.empty() || text.size() > 18) {
    return invalid();
  }
  for (char c : text) {
    if (!absl::ascii_isdigit(c)) return invalid();
  }
  int64_t row = 0;
  if (!absl::SimpleAtoi(text, &row) || row <= 0) return invalid();
  return row;
}

}  // namespace dynderiv::server
