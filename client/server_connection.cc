#include "client/server_connection.h"

#include <google/protobuf/util/json_util.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "client/option_hints.h"
#include "dynderiv/v1/wire_compat.pb.h"

namespace dynderiv::client {
namespace {

std::string FromEnvironment(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

}  // namespace

void AddConnectionFlags(CLI::App& cmd, ConnectionFlags& flags) {
  cmd.add_option("--server", flags.server,
                 "dynderivd address (default $DYNDERIV_SERVER, else "
                 "127.0.0.1:50051)");
  cmd.add_option("--token", flags.token,
                 "Bearer token (default $DYNDERIV_TOKEN)");
  cmd.add_option("--tls-ca", flags.tls_ca,
                 "PEM file of the CA that signed the daemon's certificate: "
                 "connect with TLS")
      ->type_name(kFileValue);
  cmd.add_option("--timeout", flags.timeout_s,
                 "Seconds a call may take (default 60)");
  cmd.add_flag("--json", flags.json, "JSON output (proto field names)");
}

ServerConnection::ServerConnection(const ConnectionFlags& flags)
    : address_(flags.server.empty()
                   ? FromEnvironment("DYNDERIV_SERVER", "127.0.0.1:50051")
                   : flags.server),
      token_(flags.token.empty() ? FromEnvironment("DYNDERIV_TOKEN", "")
                                 : flags.token),
      timeout_s_(flags.timeout_s) {
  std::shared_ptr<grpc::ChannelCredentials> credentials =
      grpc::InsecureChannelCredentials();
  if (!flags.tls_ca.empty()) {
    std::ifstream in(flags.tls_ca);
    std::ostringstream pem;
    pem << in.rdbuf();
    grpc::SslCredentialsOptions options;
    options.pem_root_certs = pem.str();
    credentials = grpc::SslCredentials(options);
  }
  channel_ = grpc::CreateChannel(address_, credentials);
  stub_ = v1::DerivativeService::NewStub(channel_);
}

std::unique_ptr<grpc::ClientContext> ServerConnection::Context(
    bool deadline) const {
  auto context = std::make_unique<grpc::ClientContext>();
  if (!token_.empty())
    context->AddMetadata("authorization", "Bearer " + token_);
  if (deadline) {
    context->set_deadline(
        std::chrono::system_clock::now() +
        std::chrono::milliseconds(static_cast<int64_t>(timeout_s_ * 1000)));
  }
  return context;
}

int ExitCodeForRpc(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return kExitOk;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::NOT_FOUND:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::OUT_OF_RANGE:
    case grpc::StatusCode::ALREADY_EXISTS:
      return kExitBadRequest;
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
      return kExitUnauthorized;
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return kExitRetryLater;
    default:
      return kExitError;
  }
}

int ReportRpcError(const grpc::Status& status, const std::string& command,
                   std::ostream& err) {
  static const char* kNames[] = {"OK",
                                 "CANCELLED",
                                 "UNKNOWN",
                                 "INVALID_ARGUMENT",
                                 "DEADLINE_EXCEEDED",
                                 "NOT_FOUND",
                                 "ALREADY_EXISTS",
                                 "PERMISSION_DENIED",
                                 "RESOURCE_EXHAUSTED",
                                 "FAILED_PRECONDITION",
                                 "ABORTED",
                                 "OUT_OF_RANGE",
                                 "UNIMPLEMENTED",
                                 "INTERNAL",
                                 "UNAVAILABLE",
                                 "DATA_LOSS",
                                 "UNAUTHENTICATED"};
  const int code = status.error_code();
  err << "dynderiv " << command << ": "
      << (code >= 0 && code <= 16 ? kNames[code] : "ERROR") << ": "
      << status.error_message() << "\n";
  v1::ErrorStatus details;
  if (!status.error_details().empty() &&
      details.ParseFromString(status.error_details())) {
    for (const auto& any : details.details()) {
      v1::BadRequest bad;
      if (!bad.ParseFromString(any.value())) continue;
      // One line per bad field (the message lists them all on one).
      if (bad.field_violations_size() < 2) continue;
      for (const auto& v : bad.field_violations()) {
        err << "  " << v.description() << "\n";
      }
    }
  }
  return ExitCodeForRpc(status.error_code());
}

std::string ToJson(const google::protobuf::Message& message) {
  std::string out;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.add_whitespace = true;
  // Scripts read zeros too (a derivative of exactly 0, step 0).
  options.always_print_primitive_fields = true;
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  return out;
}

}  // namespace dynderiv::client
