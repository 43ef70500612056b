#ifndef DYNDERIV_CLIENT_SERVER_CONNECTION_H_
#define DYNDERIV_CLIENT_SERVER_CONNECTION_H_

#include <grpcpp/grpcpp.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>

#include "dynderiv/v1/service.grpc.pb.h"

namespace dynderiv::client {

// The exit codes of the commands that talk to dynderivd (README, "Exit
// codes"): scripts can tell a bad request from a refusal from "try later".
enum RemoteExit {
  kExitOk = 0,
  kExitError = 1,         // anything else (internal, data loss, ...)
  kExitBadRequest = 2,    // INVALID_ARGUMENT, NOT_FOUND, FAILED_PRECONDITION
  kExitCancelled = 3,     // the case ended CANCELLED
  kExitCaseFailed = 4,    // the case ended FAILED
  kExitUnauthorized = 5,  // UNAUTHENTICATED, PERMISSION_DENIED
  kExitRetryLater = 6,    // UNAVAILABLE, RESOURCE_EXHAUSTED, DEADLINE_EXCEEDED
  kExitNotServing = 7,    // `health`: the daemon answers NOT_SERVING
};

// --server, --token, --tls-ca and --json, shared by the remote commands.
struct ConnectionFlags {
  std::string server;  // default $DYNDERIV_SERVER, else 127.0.0.1:50051
  std::string token;   // default $DYNDERIV_TOKEN
  std::string tls_ca;  // PEM of the daemon's CA: use TLS
  double timeout_s = 60.0;
  bool json = false;
};

void AddConnectionFlags(CLI::App& cmd, ConnectionFlags& flags);

// A channel to the daemon with the token attached to every call.
class ServerConnection {
 public:
  explicit ServerConnection(const ConnectionFlags& flags);

  v1::DerivativeService::Stub& stub() { return *stub_; }
  grpc::Channel& channel() { return *channel_; }
  // A context carrying the token and the deadline (none for streams).
  std::unique_ptr<grpc::ClientContext> Context(bool deadline = true) const;
  const std::string& address() const { return address_; }

 private:
  std::string address_;
  std::string token_;
  double timeout_s_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::DerivativeService::Stub> stub_;
};

// Prints "dynderiv CMD: CODE: message" (and the field of a bad request)
// to `err`; returns the exit code for the status.
int ReportRpcError(const grpc::Status& status, const std::string& command,
                   std::ostream& err);
int ExitCodeForRpc(grpc::StatusCode code);

// A message in the proto JSON mapping with the proto's field names.
std::string ToJson(const google::protobuf::Message& message);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_SERVER_CONNECTION_H_
