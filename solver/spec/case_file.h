#ifndef DYNDERIV_SOLVER_SPEC_CASE_FILE_H_
#define DYNDERIV_SOLVER_SPEC_CASE_FILE_H_

#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"

namespace dynderiv::spec {

// Parses a case in the canonical proto3 JSON mapping of CaseSpec. Unknown
// fields are errors (a misspelt field must not silently take its default).
// INVALID_ARGUMENT names `source` and the parser's reason (which names the
// field).
absl::StatusOr<v1::CaseSpec> ParseCaseJson(const std::string& json,
                                           const std::string& source);

// Reads and parses a case file; NOT_FOUND when it cannot be read.
absl::StatusOr<v1::CaseSpec> ReadCaseFile(const std::string& path);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_CASE_FILE_H_
