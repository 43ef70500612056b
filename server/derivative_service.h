#ifndef DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_
#define DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_

#include "dynderiv/v1/service.grpc.pb.h"
#include "server/case_scheduler.h"
#include "server/case_store.h"
#include "server/derivative_store.h"
#include "server/event_hub.h"
#include "server/history_store.h"
#include "server/token_auth.h"

namespace dynderiv::server {

// dynderiv.v1.DerivativeService on gRPC's callback API. It only
// translates: it authorizes, checks the request's own fields, calls the
// scheduler or a store and maps the status (grpc_status.h). The two
// streams are small reactors (watch_reactor.h, history_reactor.h).
class DerivativeServiceImpl final
    : public v1::DerivativeService::CallbackService {
 public:
  DerivativeServiceImpl(CaseScheduler& scheduler, CaseStore& cases,
                        HistoryStore& history, DerivativeStore& derivatives,
                        EventHub& hub, const TokenAuthenticator& auth)
      : scheduler_(scheduler),
        cases_(cases),
        history_(history),
        derivatives_(derivatives),
        hub_(hub),
        auth_(auth) {}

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

 private:
  absl::StatusOr<Principal> Authorize(grpc::CallbackServerContext* context,
                                      Role needed, absl::string_view action);

  CaseScheduler& scheduler_;
  CaseStore& cases_;
  HistoryStore& history_;
  DerivativeStore& derivatives_;
  EventHub& hub_;
  const TokenAuthenticator& auth_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DERIVATIVE_SERVICE_H_
