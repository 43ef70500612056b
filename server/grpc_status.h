#ifndef DYNDERIV_SERVER_GRPC_STATUS_H_
#define DYNDERIV_SERVER_GRPC_STATUS_H_

#include <grpcpp/support/status.h>

#include "absl/status/status.h"

namespace dynderiv::server {

// The one place absl::Status becomes grpc::Status. The codes are the same
// canonical codes; INVALID_ARGUMENT also carries a google.rpc.BadRequest
// (see error_details.proto) naming the field the message starts with,
// prefixed by `field_prefix` ("spec." for a case spec).
grpc::Status ToGrpcStatus(const absl::Status& status,
                          const std::string& field_prefix = "");

// The field path an error message starts with ("motion.pitch.k = …" →
// "motion.pitch.k"); empty when it names none.
std::string LeadingFieldPath(absl::string_view message);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_GRPC_STATUS_H_
