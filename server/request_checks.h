#ifndef DYNDERIV_SERVER_REQUEST_CHECKS_H_
#define DYNDERIV_SERVER_REQUEST_CHECKS_H_

#include <cstdint>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"

namespace dynderiv::server {

// The service's checks of request fields other than the spec, each an
// INVALID_ARGUMENT naming the field, the value and what is allowed. They
// return the effective page or chunk size (defaults applied).
absl::StatusOr<uint32_t> CheckListCases(const v1::ListCasesRequest& r);
absl::StatusOr<uint32_t> CheckTimeHistory(const v1::GetTimeHistoryRequest& r);
absl::StatusOr<uint32_t> CheckQuery(const v1::QueryDerivativesRequest& r);
absl::Status CheckNormalization(v1::Normalization n, const char* field);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_REQUEST_CHECKS_H_
