#ifndef DYNDERIV_SERVER_WORKER_SERVICE_H_
#define DYNDERIV_SERVER_WORKER_SERVICE_H_

#include "dynderiv/v1/worker.grpc.pb.h"
#include "server/slurm_executor.h"

namespace dynderiv::server {

// dynderiv.v1.WorkerService: translates between the wire and the Slurm
// executor, which authenticates each call by its job's worker token. It
// listens on its own address (worker_listen), apart from the user
// service, so that the nodes can reach it without the user service being
// reachable from the cluster network.
class WorkerServiceImpl final : public v1::WorkerService::CallbackService {
 public:
  explicit WorkerServiceImpl(SlurmExecutor& executor) : executor_(executor) {}

  grpc::ServerUnaryReactor* StartRun(grpc::CallbackServerContext* context,
                                     const v1::StartRunRequest* request,
                                     v1::StartRunResponse* response) override;
  grpc::ServerUnaryReactor* Report(grpc::CallbackServerContext* context,
                                   const v1::ReportRequest* request,
                                   v1::ReportResponse* response) override;
  grpc::ServerUnaryReactor* FinishRun(grpc::CallbackServerContext* context,
                                      const v1::FinishRunRequest* request,
                                      v1::FinishRunResponse* response) override;

 private:
  SlurmExecutor& executor_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_WORKER_SERVICE_H_
