#include "server/daemon.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "server/server_log.h"
#include "server/slurm_executor.h"
#include "server/worker_pool.h"
#include "solver/status/status_macros.h"

#ifndef DYNDERIV_VERSION
#define DYNDERIV_VERSION "0.0.0"
#endif

namespace dynderiv::server {
namespace {

constexpr const char* kServiceName = "dynderiv.v1.DerivativeService";

absl::StatusOr<std::string> ReadPem(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("tls: cannot read ", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> Credentials(
    const DaemonConfig& c) {
  if (c.tls_cert.empty()) return grpc::InsecureServerCredentials();
  ASSIGN_OR_RETURN(auto cert, ReadPem(c.tls_cert));
  ASSIGN_OR_RETURN(auto key, ReadPem(c.tls_key));
  grpc::SslServerCredentialsOptions options;
  options.pem_key_cert_pairs.push_back({key, cert});
  return grpc::SslServerCredentials(options);
}

}  // namespace

absl::StatusOr<std::unique_ptr<Daemon>> Daemon::Start(
    const DaemonConfig& config) {
  RETURN_IF_ERROR(ValidateDaemonConfig(config));
  std::unique_ptr<Daemon> d(new Daemon());
  d->config_ = config;
  // Every part that builds a case's grid finds the uploads here.
  d->config_.limits.uploaded_grid_dir =
      (std::filesystem::path(config.data_dir) / "grids").string();
  const DaemonConfig& c = d->config_;
  std::error_code ec;
  std::filesystem::create_directories(config.data_dir, ec);
  if (ec) {
    return absl::InternalError(absl::StrCat("data_dir ", config.data_dir,
                                            ": cannot create: ", ec.message()));
  }
  ASSIGN_OR_RETURN(InstanceLock lock,
                   InstanceLock::Acquire(config.db, config.data_dir));
  d->lock_ = std::make_unique<InstanceLock>(std::move(lock));
  ASSIGN_OR_RETURN(auto pool, ConnectionPool::Open(config.db));
  d->pool_ = std::move(pool);
  d->cases_ = std::make_unique<CaseStore>(*d->pool_);
  d->history_ = std::make_unique<HistoryStore>(*d->pool_);
  d->derivatives_ = std::make_unique<DerivativeStore>(*d->pool_);
  d->grids_ =
      std::make_unique<GridStore>(*d->pool_, c.limits.uploaded_grid_dir);
  d->hub_ = std::make_unique<EventHub>();
  d->queue_ = std::make_unique<CaseQueue>(config.max_queue);
  WorkerOptions workers;
  workers.workers = config.workers;
  // Never more solver threads than cores, whatever a case asks for.
  const int cores = AvailableCores();
  workers.max_threads_per_case =
      SolverThreadsPerCase(cores, config.workers, cores);
  workers.threads_per_case =
      std::min(config.threads_per_case, workers.max_threads_per_case);
  if (config.workers > cores) {
    LogWarning(config.workers, " workers on ", cores,
               " cores: running cases will share cores");
  }
  if (workers.threads_per_case < config.threads_per_case) {
    LogWarning("threads_per_case = ", config.threads_per_case, " with ",
               config.workers, " workers would run more solver threads than ",
               "the ", cores, " cores here; using ", workers.threads_per_case);
  }
  workers.data_dir = config.data_dir;
  workers.limits = c.limits;
  workers.solver_version = DYNDERIV_VERSION;
  // The grids of up to 8 cases, and no more cells than 4 of the largest
  // allowed, wait for their workers (PreparedCases).
  d->prepared_ = std::make_unique<PreparedCases>(8, 4 * c.limits.max_cells);
  SlurmExecutor* slurm_executor = nullptr;
  if (config.executor == "slurm") {
    SlurmOptions slurm = config.slurm;
    if (slurm.worker_tls_ca.empty()) slurm.worker_tls_ca = config.tls_cert;
    slurm.data_dir = config.data_dir;
    slurm.limits = c.limits;
    slurm.solver_version = DYNDERIV_VERSION;
    d->cluster_jobs_ = std::make_unique<ClusterJobStore>(*d->pool_);
    d->slurm_ = std::make_unique<SlurmCommands>();
    auto executor = std::make_unique<SlurmExecutor>(
        *d->queue_, *d->cases_, *d->history_, *d->cluster_jobs_, *d->hub_,
        *d->prepared_, *d->slurm_, slurm);
    slurm_executor = executor.get();
    d->executor_ = std::move(executor);
  } else {
    d->executor_ = std::make_unique<WorkerPool>(
        *d->queue_, *d->cases_, *d->history_, *d->hub_, *d->prepared_, workers);
  }
  SchedulerOptions scheduling;
  scheduling.limits = c.limits;
  d->scheduler_ =
      std::make_unique<CaseScheduler>(*d->cases_, *d->queue_, *d->executor_,
                                      *d->hub_, *d->prepared_, scheduling);
  RETURN_IF_ERROR(d->scheduler_->Recover());
  d->auth_ = std::make_unique<TokenAuthenticator>(config.tokens);
  GridUploadLimits uploads;
  uploads.max_bytes = c.limits.max_grid_bytes;
  uploads.max_cells = c.limits.max_cells;
  d->service_ = std::make_unique<DerivativeServiceImpl>(
      *d->scheduler_, *d->cases_, *d->history_, *d->derivatives_, *d->grids_,
      *d->hub_, *d->auth_, uploads);

  ASSIGN_OR_RETURN(auto credentials, Credentials(config));
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(config.listen, credentials, &port);
  builder.RegisterService(d->service_.get());
  builder.SetMaxReceiveMessageSize(static_cast<int>(config.max_request_bytes));
  d->server_ = builder.BuildAndStart();
  if (d->server_ == nullptr || port == 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen on ", config.listen,
                     " (in use, or not an address of this machine)"));
  }
  const auto colon = config.listen.rfind(':');
  d->address_ = absl::StrCat(config.listen.substr(0, colon), ":", port);
  if (!config.http.empty()) {
    d->web_api_ =
        std::make_unique<WebApi>(*d->cases_, *d->history_, *d->derivatives_);
    WebReportOptions web;
    web.address = config.http;
    web.web_root = config.web_root;
    web.chart_js = config.chart_js;
    web.reference_dir = config.reference_dir;
    auto started = WebReportServer::Start(web, *d->web_api_, *d->auth_);
    if (!started.ok()) {
      d->server_->Shutdown();
      return started.status();
    }
    d->web_ = *std::move(started);
    LogInfo("web report on http://", d->web_->address(), "/");
  }
  if (slurm_executor != nullptr) {
    // Apart from the user service: the nodes reach this one, and it takes
    // worker tokens only.
    d->worker_service_ = std::make_unique<WorkerServiceImpl>(*slurm_executor);
    grpc::ServerBuilder workers_builder;
    int worker_port = 0;
    workers_builder.AddListeningPort(config.slurm.worker_listen, credentials,
                                     &worker_port);
    workers_builder.RegisterService(d->worker_service_.get());
    workers_builder.SetMaxReceiveMessageSize(64 << 20);
    d->worker_server_ = workers_builder.BuildAndStart();
    if (d->worker_server_ == nullptr || worker_port == 0) {
      d->server_->Shutdown();
      return absl::UnavailableError(
          absl::StrCat("slurm.worker_listen: cannot listen on ",
                       config.slurm.worker_listen));
    }
    const auto wcolon = config.slurm.worker_listen.rfind(':');
    d->worker_address_ = absl::StrCat(
        config.slurm.worker_listen.substr(0, wcolon), ":", worker_port);
    slurm_executor->SetWorkerAddress(config.slurm.worker_address.empty()
                                         ? d->worker_address_
                                         : config.slurm.worker_address);
    LogInfo("worker service for Slurm jobs on ", d->worker_address_);
    if (config.slurm.worker_address.empty() &&
        absl::EndsWith(config.slurm.worker_listen, ":0")) {
      LogWarning("slurm.worker_listen ", config.slurm.worker_listen,
                 " picks a new port at every start: jobs running across a "
                 "restart will not reach the daemon; give a fixed port");
    }
  }
  auto* health = d->server_->GetHealthCheckService();
  health->SetServingStatus(true);
  health->SetServingStatus(kServiceName, true);
  d->executor_->Start();
  LogInfo("dynderivd ", DYNDERIV_VERSION, " serving dynderiv.v1 on ",
          d->address_, config.tls_cert.empty() ? " (plaintext)" : " (TLS)",
          ", ",
          slurm_executor != nullptr
              ? absl::StrCat("cases as Slurm jobs of ",
                             config.slurm.cpus_per_task, " CPUs")
              : absl::StrCat(config.workers, " workers x ",
                             workers.threads_per_case, " threads (at most ",
                             workers.max_threads_per_case, " a case, ", cores,
                             " cores)"),
          ", store ", config.db,
          d->auth_->enabled()
              ? absl::StrCat(", ", config.tokens.size(), " tokens")
              : std::string(", no tokens (anyone on this machine is admin)"));
  return d;
}

void Daemon::Drain() {
  if (drained_) return;
  drained_ = true;
  LogInfo("draining: refusing new cases, checkpointing running ones");
  auto* health = server_->GetHealthCheckService();
  health->SetServingStatus(false);
  health->SetServingStatus(kServiceName, false);
  scheduler_->StartDrain();
  // Workers on cluster nodes keep running and report to the next start.
  if (worker_server_ != nullptr) {
    worker_server_->Shutdown(std::chrono::system_clock::now() +
                             std::chrono::milliseconds(500));
    worker_server_->Wait();
  }
  executor_->Drain();
  executor_->Join();
  // Streams still open (watchers) are cut after a grace period.
  server_->Shutdown(std::chrono::system_clock::now() +
                    std::chrono::milliseconds(500));
  server_->Wait();
  if (web_) web_->Stop();
  LogInfo(worker_server_ != nullptr
              ? "drained; cluster jobs run on and are followed at the next "
                "start"
              : "drained; every unfinished case is queued for the next start");
}

Daemon::~Daemon() {
  if (server_ != nullptr) Drain();
}

}  // namespace dynderiv::server
