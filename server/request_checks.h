#ifndef DYNDERIV_SERVER_REQUEST_CHECKS_H_
#define DYNDERIV_SERVER_REQUEST_CHECKS_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {

// The service's checks of request fields other than the spec, each an
// INVALID_ARGUMENT naming the field, the value and what is allowed. They
// return the effective page or chunk size (defaults applied).
absl::StatusOr<uint32_t> CheckListCases(const v1::ListCasesRequest& r);
absl::StatusOr<uint32_t> CheckTimeHistory(const v1::GetTimeHistoryRequest& r);
absl::StatusOr<uint32_t> CheckQuery(const v1::QueryDerivativesRequest& r);
absl::Status CheckNormalization(v1::Normalization n, const char* field);

// A name or tag people read: 1..max_length of letters, digits, space and
// _ . + - : , ( ). Adds a violation naming `field` otherwise.
void CheckLabel(const std::string& value, const std::string& field,
                size_t max_length, FieldViolationList& violations);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_REQUEST_CHECKS_H_
