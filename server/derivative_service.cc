#include "server/derivative_service.h"

#include "server/case_id.h"
#include "server/grpc_status.h"
#include "server/request_checks.h"
#include "server/stream_reactors.h"

namespace dynderiv::server {

absl::StatusOr<Principal> DerivativeServiceImpl::Authorize(
    grpc::CallbackServerContext* context, Role needed,
    absl::string_view action) {
  const auto& metadata = context->client_metadata();
  auto it = metadata.find("authorization");
  const absl::string_view header =
      it == metadata.end()
          ? absl::string_view()
          : absl::string_view(it->second.data(), it->second.size());
  return auth_.Authorize(header, needed, action);
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::SubmitCase(
    grpc::CallbackServerContext* context, const v1::SubmitCaseRequest* request,
    v1::SubmitCaseResponse* response) {
  auto who = Authorize(context, Role::kSubmit, "SubmitCase");
  if (!who.ok()) return Reply(context, who.status());
  if (const std::string& grid = request->spec().grid().uploaded_grid();
      !grid.empty()) {
    if (auto s = grids_.CheckUse(grid, *who, "spec.grid.uploaded_grid");
        !s.ok()) {
      return Reply(context, s);
    }
  }
  SubmitRequest submit;
  submit.spec = request->spec();
  submit.request_id = request->request_id();
  submit.priority = request->priority();
  submit.force = request->force();
  submit.owner = who->name;
  // The reactor is finished by whichever thread answers: this one for a
  // repeat or a bad spec, a validation thread once a new case's grid is
  // built (gRPC keeps `response` alive until Finish).
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  scheduler_.SubmitAsync(
      submit, [reactor, response](absl::StatusOr<SubmitOutcome> outcome) {
        if (!outcome.ok()) {
          reactor->Finish(ToGrpcStatus(outcome.status()));
          return;
        }
        *response->mutable_case_() = std::move(outcome->c);
        response->set_existing(outcome->existing);
        reactor->Finish(grpc::Status::OK);
      });
  return reactor;
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::GetCase(
    grpc::CallbackServerContext* context, const v1::GetCaseRequest* request,
    v1::Case* response) {
  auto who = Authorize(context, Role::kRead, "GetCase");
  if (!who.ok()) return Reply(context, who.status());
  auto id = ParseCaseId(request->id(), "id");
  if (!id.ok()) return Reply(context, id.status());
  auto c = cases_.Get(*id);
  if (!c.ok()) return Reply(context, c.status());
  *response = *std::move(c);
  return Reply(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::ListCases(
    grpc::CallbackServerContext* context, const v1::ListCasesRequest* request,
    v1::ListCasesResponse* response) {
  auto who = Authorize(context, Role::kRead, "ListCases");
  if (!who.ok()) return Reply(context, who.status());
  auto page_size = CheckListCases(*request);
  if (!page_size.ok()) return Reply(context, page_size.status());
  auto page = cases_.List(*request, *page_size);
  if (!page.ok()) return Reply(context, page.status());
  *response = *std::move(page);
  return Reply(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::CancelCase(
    grpc::CallbackServerContext* context, const v1::CancelCaseRequest* request,
    v1::Case* response) {
  auto who = Authorize(context, Role::kSubmit, "CancelCase");
  if (!who.ok()) return Reply(context, who.status());
  auto id = ParseCaseId(request->id(), "id");
  if (!id.ok()) return Reply(context, id.status());
  auto c = scheduler_.Cancel(*id, {who->name, who->role == Role::kAdmin});
  if (!c.ok()) return Reply(context, c.status());
  *response = *std::move(c);
  return Reply(context, absl::OkStatus());
}

grpc::ServerWriteReactor<v1::CaseEvent>* DerivativeServiceImpl::WatchCase(
    grpc::CallbackServerContext* context, const v1::WatchCaseRequest* request) {
  auto refuse = [](const absl::Status& s) {
    return new RefusedStream<v1::CaseEvent>(ToGrpcStatus(s));
  };
  auto who = Authorize(context, Role::kRead, "WatchCase");
  if (!who.ok()) return refuse(who.status());
  auto id = ParseCaseId(request->id(), "id");
  if (!id.ok()) return refuse(id.status());
  auto c = cases_.Get(*id);
  if (!c.ok()) return refuse(c.status());
  return new WatchReactor(cases_, hub_, *id, request->after_sequence(),
                          IsFinished(c->state()));
}

grpc::ServerWriteReactor<v1::TimeHistoryChunk>*
DerivativeServiceImpl::GetTimeHistory(
    grpc::CallbackServerContext* context,
    const v1::GetTimeHistoryRequest* request) {
  auto refuse = [](const absl::Status& s) {
    return new RefusedStream<v1::TimeHistoryChunk>(ToGrpcStatus(s));
  };
  auto who = Authorize(context, Role::kRead, "GetTimeHistory");
  if (!who.ok()) return refuse(who.status());
  auto id = ParseCaseId(request->case_id(), "case_id");
  if (!id.ok()) return refuse(id.status());
  auto chunk_size = CheckTimeHistory(*request);
  if (!chunk_size.ok()) return refuse(chunk_size.status());
  // Unknown cases and channels are refused before any chunk.
  const std::vector<std::string> channels(request->channels().begin(),
                                          request->channels().end());
  auto probe = history_.Read(*id, channels, 0, 1, 1);
  if (!probe.ok()) return refuse(probe.status());
  return new HistoryReactor(history_, *id, channels, request->from_step(),
                            request->stride() == 0 ? 1 : request->stride(),
                            *chunk_size);
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::GetDerivatives(
    grpc::CallbackServerContext* context,
    const v1::GetDerivativesRequest* request,
    v1::GetDerivativesResponse* response) {
  auto who = Authorize(context, Role::kRead, "GetDerivatives");
  if (!who.ok()) return Reply(context, who.status());
  auto id = ParseCaseId(request->case_id(), "case_id");
  if (!id.ok()) return Reply(context, id.status());
  if (auto s = CheckNormalization(request->normalization(), "normalization");
      !s.ok()) {
    return Reply(context, s);
  }
  auto stored = derivatives_.Get(*id, request->normalization());
  if (!stored.ok()) return Reply(context, stored.status());
  *response = *std::move(stored);
  return Reply(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::QueryDerivatives(
    grpc::CallbackServerContext* context,
    const v1::QueryDerivativesRequest* request,
    v1::QueryDerivativesResponse* response) {
  auto who = Authorize(context, Role::kRead, "QueryDerivatives");
  if (!who.ok()) return Reply(context, who.status());
  auto page_size = CheckQuery(*request);
  if (!page_size.ok()) return Reply(context, page_size.status());
  auto rows = derivatives_.Query(*request, *page_size);
  if (!rows.ok()) return Reply(context, rows.status());
  *response = *std::move(rows);
  return Reply(context, absl::OkStatus());
}

grpc::ServerReadReactor<v1::UploadGridRequest>*
DerivativeServiceImpl::UploadGrid(grpc::CallbackServerContext* context,
                                  v1::Grid* response) {
  auto who = Authorize(context, Role::kSubmit, "UploadGrid");
  if (!who.ok()) {
    // Nothing is read: the client's writes fail and it sees this status.
    class Refused : public grpc::ServerReadReactor<v1::UploadGridRequest> {
     public:
      explicit Refused(const grpc::Status& s) { Finish(s); }
      void OnDone() override { delete this; }
    };
    return new Refused(ToGrpcStatus(who.status()));
  }
  return new UploadGridReactor(context, grids_, *std::move(who), upload_limits_,
                               response);
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::GetGrid(
    grpc::CallbackServerContext* context, const v1::GetGridRequest* request,
    v1::Grid* response) {
  auto who = Authorize(context, Role::kSubmit, "GetGrid");
  if (!who.ok()) return Reply(context, who.status());
  auto grid = grids_.Get(request->sha256(), *who);
  if (!grid.ok()) return Reply(context, grid.status());
  *response = *std::move(grid);
  return Reply(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::ListGrids(
    grpc::CallbackServerContext* context,
    const v1::ListGridsRequest* /*request*/, v1::ListGridsResponse* response) {
  auto who = Authorize(context, Role::kSubmit, "ListGrids");
  if (!who.ok()) return Reply(context, who.status());
  auto grids = grids_.List(*who);
  if (!grids.ok()) return Reply(context, grids.status());
  for (v1::Grid& g : *grids) *response->add_grids() = std::move(g);
  return Reply(context, absl::OkStatus());
}

grpc::ServerUnaryReactor* DerivativeServiceImpl::DeleteGrid(
    grpc::CallbackServerContext* context, const v1::DeleteGridRequest* request,
    v1::DeleteGridResponse* response) {
  auto who = Authorize(context, Role::kSubmit, "DeleteGrid");
  if (!who.ok()) return Reply(context, who.status());
  auto removed = grids_.Delete(request->sha256(), *who);
  if (!removed.ok()) return Reply(context, removed.status());
  response->set_removed(*removed);
  return Reply(context, absl::OkStatus());
}

}  // namespace dynderiv::server
