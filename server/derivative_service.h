#ifndef DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_
#define DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_

#include "dynderiv/v1/service.grpc.pb.h"
#include "server/case_scheduler.h"
#include "server/case_store.h"
#include "server/derivative_store.h"
#include "server/event_hub.h"
#include "server/grid_store.h"
#include "server/grid_upload.h"
#include "server/history_store.h"
#include "server/token_auth.h"

namespace dynderiv::server {

// dynderiv.v1.DerivativeService on gRPC's callback API. It only
// translates: it authorizes, checks the request's own fields, calls the
// scheduler or a store and maps the status (grpc_status.h). The streams
// are small reactors (stream_reactors.h).
class DerivativeServiceImpl final
    : public v1::DerivativeService::CallbackService {
 public:
  DerivativeServiceImpl(CaseScheduler& scheduler, CaseStore& cases,
                        HistoryStore& history, DerivativeStore& derivatives,
                        GridStore& grids, EventHub& hub,
                        const TokenAuthenticator& auth,
                        GridUploadLimits upload_limits)
      : scheduler_(scheduler),
        cases_(cases),
        history_(history),
        derivatives_(derivatives),
        grids_(grids),
        hub_(hub),
        auth_(auth),
        upload_limits_(upload_limits) {}

  grpc::ServerUnaryReactor* SubmitCase(
      grpc::CallbackServerContext* context,
      const v1::SubmitCaseRequest* request,
      v1::SubmitCaseResponse* response) override;
  grpc::ServerUnaryReactor* GetCase(grpc::CallbackServerContext* context,
                                    const v1::GetCaseRequest* request,
                                    v1::Case* response) override;
  grpc::ServerUnaryReactor* ListCases(grpc::CallbackServerContext* context,
                                      const v1::ListCasesRequest* request,
                                      v1::ListCasesResponse* response) override;
  grpc::ServerUnaryReactor* CancelCase(grpc::CallbackServerContext* context,
                                       const v1::CancelCaseRequest* request,
                                       v1::Case* response) override;
  grpc::ServerWriteReactor<v1::CaseEvent>* WatchCase(
      grpc::CallbackServerContext* context,
      const v1::WatchCaseRequest* request) override;
  grpc::ServerWriteReactor<v1::TimeHistoryChunk>* GetTimeHistory(
      grpc::CallbackServerContext* context,
      const v1::GetTimeHistoryRequest* request) override;
  grpc::ServerUnaryReactor* GetDerivatives(
      grpc::CallbackServerContext* context,
      const v1::GetDerivativesRequest* request,
      v1::GetDerivativesResponse* response) override;
  grpc::ServerUnaryReactor* QueryDerivatives(
      grpc::CallbackServerContext* context,
      const v1::QueryDerivativesRequest* request,
      v1::QueryDerivativesResponse* response) override;
  grpc::ServerReadReactor<v1::UploadGridRequest>* UploadGrid(
      grpc::CallbackServerContext* context, v1::Grid* response) override;
  grpc::ServerUnaryReactor* GetGrid(grpc::CallbackServerContext* context,
                                    const v1::GetGridRequest* request,
                                    v1::Grid* response) override;
  grpc::ServerUnaryReactor* ListGrids(grpc::CallbackServerContext* context,
                                      const v1::ListGridsRequest* request,
                                      v1::ListGridsResponse* response) override;
  grpc::ServerUnaryReactor* DeleteGrid(
      grpc::CallbackServerContext* context,
      const v1::DeleteGridRequest* request,
      v1::DeleteGridResponse* response) override;

 private:
  absl::StatusOr<Principal> Authorize(grpc::CallbackServerContext* context,
                                      Role needed, absl::string_view action);

  CaseScheduler& scheduler_;
  CaseStore& cases_;
  HistoryStore& history_;
  DerivativeStore& derivatives_;
  GridStore& grids_;
  EventHub& hub_;
  const TokenAuthenticator& auth_;
  const GridUploadLimits upload_limits_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_
