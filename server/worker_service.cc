#include "server/worker_service.h"

#include "server/case_id.h"
#include "server/grpc_status.h"
#include "server/token_auth.h"

namespace dynderiv::server {
namespace {

// The bearer token of the call ("" when there is none or it is malformed:
// the executor then refuses the call as one without its job's token).
std::string WorkerToken(grpc::CallbackServerContext* context) {
  const auto& metadata = context->client_metadata();
  auto it = metadata.find("authorization");
  if (it == metadata.end()) return "";
  auto token =
      BearerToken(absl::string_view(it->second.data(), it->second.size()));
  return token.ok() ? std::string(*token) : "";
}

}  // namespace

grpc::ServerUnaryReactor* WorkerServiceImpl::StartRun(
    grpc::CallbackServerContext* context, const v1::StartRunRequest* request,
    v1::StartRunResponse* response) {
  auto id = ParseCaseId(request->case_id(), "case_id");
  if (!id.ok()) return Reply(context, id.status());
  auto started = executor_.StartRun(*id, WorkerToken(context), *request);
  if (started.ok()) *response = *std::move(started);
  return Reply(context, started.status());
}

grpc::ServerUnaryReactor* WorkerServiceImpl::Report(
    grpc::CallbackServerContext* context, const v1::ReportRequest* request,
    v1::ReportResponse* /*response*/) {
  auto id = ParseCaseId(request->case_id(), "case_id");
  if (!id.ok()) return Reply(context, id.status());
  return Reply(context, executor_.Report(*id, WorkerToken(context), *request));
}

grpc::ServerUnaryReactor* WorkerServiceImpl::FinishRun(
    grpc::CallbackServerContext* context, const v1::FinishRunRequest* request,
    v1::FinishRunResponse* /*response*/) {
  auto id = ParseCaseId(request->case_id(), "case_id");
  if (!id.ok()) return Reply(context, id.status());
  return Reply(context,
               executor_.FinishRun(*id, WorkerToken(context), *request));
}

}  // namespace dynderiv::server
