#include "server/worker_service.h"

#include "absl/strings/ascii.h"
#include "absl/strings/strip.h"
#include "server/case_id.h"
#include "server/grpc_status.h"

namespace dynderiv::server {
namespace {

// The bearer token of the call ("" when there is none).
std::string WorkerToken(grpc::CallbackServerContext* context) {
  const auto& metadata = context->client_metadata();
  auto it = metadata.find("authorization");
  if (it == metadata.end()) return "";
  absl::string_view header(it->second.data(), it->second.size());
  if (!absl::ConsumePrefix(&header, "Bearer ")) return "";
  return std::string(absl::StripAsciiWhitespace(header));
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
