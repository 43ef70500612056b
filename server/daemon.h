#ifndef DYNDERIV_SERVER_DAEMON_H_
#define DYNDERIV_SERVER_DAEMON_H_

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "server/case_executor.h"
#include "server/case_queue.h"
#include "server/case_scheduler.h"
#include "server/case_store.h"
#include "server/cluster_job_store.h"
#include "server/connection_pool.h"
#include "server/daemon_config.h"
#include "server/derivative_service.h"
#include "server/derivative_store.h"
#include "server/event_hub.h"
#include "server/grid_store.h"
#include "server/history_store.h"
#include "server/instance_lock.h"
#include "server/slurm_client.h"
#include "server/token_auth.h"
#include "server/web_api.h"
#include "server/web_report_server.h"
#include "server/worker_service.h"

namespace dynderiv::server {

// dynderivd assembled: the store, the queue, the executor (worker threads,
// or Slurm jobs with their worker service) and the gRPC server (the
// service, grpc.health.v1, reflection), started from a validated config.
// Tests and benchmarks run it in process.
class Daemon {
 public:
  // Opens (migrating) the store, recovers interrupted cases, starts the
  // workers and listens. UNAVAILABLE when the address cannot be bound.
  static absl::StatusOr<std::unique_ptr<Daemon>> Start(
      const DaemonConfig& config);
  ~Daemon();

  // The address actually bound (port 0 in the config picks one).
  const std::string& address() const { return address_; }
  // The worker service's address (executor "slurm"; else "").
  const std::string& worker_address() const { return worker_address_; }
  // Health NOT_SERVING, no new cases, running cases checkpointed and
  // requeued, then the server stops. Returns when all of it is done.
  void Drain();

  CaseStore& cases() { return *cases_; }
  HistoryStore& history() { return *history_; }
  DerivativeStore& derivatives() { return *derivatives_; }

 private:
  Daemon() = default;

  DaemonConfig config_;
  // Declared first of the resources, so released after all of them.
  std::unique_ptr<InstanceLock> lock_;
  std::string address_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<CaseStore> cases_;
  std::unique_ptr<HistoryStore> history_;
  std::unique_ptr<DerivativeStore> derivatives_;
  std::unique_ptr<GridStore> grids_;
  std::unique_ptr<EventHub> hub_;
  std::unique_ptr<CaseQueue> queue_;
  std::unique_ptr<PreparedCases> prepared_;
  std::unique_ptr<ClusterJobStore> cluster_jobs_;
  std::unique_ptr<SlurmClient> slurm_;
  std::unique_ptr<CaseExecutor> executor_;
  std::unique_ptr<WorkerServiceImpl> worker_service_;
  std::unique_ptr<grpc::Server> worker_server_;
  std::string worker_address_;
  std::unique_ptr<CaseScheduler> scheduler_;
  std::unique_ptr<TokenAuthenticator> auth_;
  std::unique_ptr<DerivativeServiceImpl> service_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<WebApi> web_api_;
  std::unique_ptr<WebReportServer> web_;
  bool drained_ = false;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DAEMON_H_
