#ifndef DYNDERIV_SERVER_GRPC_STATUS_H_
#define DYNDERIV_SERVER_GRPC_STATUS_H_

#include <grpcpp/grpcpp.h>
#include <grpcpp/support/status.h>

#include "absl/status/status.h"

namespace dynderiv::server {

// The one place absl::Status becomes grpc::Status. The codes are the same
// canonical codes; INVALID_ARGUMENT also carries a google.rpc.BadRequest
// (see error_details.proto) with one field violation per violation the
// status carries (status/field_violation.h): the field is its path as
// given ("spec.flow.mach" for a case spec, "priority" for the request's
// own), the description "path = value: allowed". A status without
// violations gets one violation with no field and its message.
grpc::Status ToGrpcStatus(const absl::Status& status);

// A unary call answered at once with `status`: what a callback service's
// method returns when it has nothing to wait for.
grpc::ServerUnaryReactor* Reply(grpc::CallbackServerContext* context,
                                const absl::Status& status);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_GRPC_STATUS_H_
