#include "server/grpc_status.h"

#include "absl/strings/str_cat.h"
#include "dynderiv/v1/wire_compat.pb.h"
#include "solver/status/field_violation.h"

namespace dynderiv::server {

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  const auto code = static_cast<grpc::StatusCode>(status.code());
  const std::string message(status.message());
  if (status.code() != absl::StatusCode::kInvalidArgument) {
    return grpc::Status(code, message);
  }
  v1::BadRequest bad_request;
  const std::vector<FieldViolation> violations = FieldViolationsOf(status);
  for (const FieldViolation& v : violations) {
    auto* out = bad_request.add_field_violations();
    out->set_field(v.path);
    out->set_description(v.value.empty() ? absl::StrCat(v.path, ": ", v.allowed)
                                         : absl::StrCat(v.path, " = ", v.value,
                                                        ": ", v.allowed));
  }
  if (violations.empty()) {
    bad_request.add_field_violations()->set_description(message);
  }
  v1::ErrorStatus details;
  details.set_code(static_cast<int>(code));
  details.set_message(message);
  // Packed by hand: the type URL is the standard message's, whose wire
  // format this is.
  auto* any = details.add_details();
  any->set_type_url("type.googleapis.com/google.rpc.BadRequest");
  any->set_value(bad_request.SerializeAsString());
  return grpc::Status(code, message, details.SerializeAsString());
}

grpc::ServerUnaryReactor* Reply(grpc::CallbackServerContext* context,
                                const absl::Status& status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(ToGrpcStatus(status));
  return reactor;
}

}  // namespace dynderiv::server
