#include "server/grpc_status.h"

#include "absl/strings/ascii.h"
#include "dynderiv/v1/wire_compat.pb.h"

namespace dynderiv::server {

std::string LeadingFieldPath(absl::string_view message) {
  size_t n = 0;
  auto word_char = [](char c) {
    return absl::ascii_isalnum(c) || c == '_' || c == '.' || c == '[' ||
           c == ']';
  };
  while (n < message.size() && word_char(message[n])) ++n;
  // A path is followed by " =", ":" or " has"/" is"/" must" …, and holds
  // no upper case (messages start "The …" otherwise).
  if (n == 0 || n == message.size()) return "";
  for (size_t i = 0; i < n; ++i) {
    if (absl::ascii_isupper(message[i])) return "";
  }
  const char next = message[n];
  if (next != ' ' && next != ':') return "";
  return std::string(message.substr(0, n));
}

grpc::Status ToGrpcStatus(const absl::Status& status,
                          const std::string& field_prefix) {
  if (status.ok()) return grpc::Status::OK;
  const auto code = static_cast<grpc::StatusCode>(status.code());
  const std::string message(status.message());
  if (status.code() != absl::StatusCode::kInvalidArgument) {
    return grpc::Status(code, message);
  }
  v1::BadRequest bad_request;
  auto* violation = bad_request.add_field_violations();
  const std::string field = LeadingFieldPath(message);
  violation->set_field(field.empty() ? "" : field_prefix + field);
  violation->set_description(message);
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

}  // namespace dynderiv::server
