#include "client/worker_command.h"

#include <grpcpp/grpcpp.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "client/option_hints.h"
#include "client/reporting_sink.h"
#include "client/server_connection.h"
#include "server/case_execution.h"
#include "server/case_id.h"
#include "server/run_recorder.h"

namespace dynderiv::client {
namespace {

// The run's stop flag, raised from the signal handler (an atomic store).
run::CancelToken* g_cancel = nullptr;
volatile std::sig_atomic_t g_signalled = 0;

extern "C" void StopAtNextStep(int /*signal*/) {
  g_signalled = 1;
  if (g_cancel != nullptr) g_cancel->Cancel();
}

// The step of the last checkpoint written.
class CheckpointStep : public run::RunObserver {
 public:
  void OnCheckpoint(int step) override { step_ = step; }
  int step() const { return step_; }

 private:
  int step_ = 0;
};

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "";
  return name;
}

std::shared_ptr<grpc::ChannelCredentials> Credentials(
    const std::string& tls_ca) {
  if (tls_ca.empty()) return grpc::InsecureChannelCredentials();
  std::ifstream in(tls_ca);
  std::ostringstream pem;
  pem << in.rdbuf();
  grpc::SslCredentialsOptions options;
  options.pem_root_certs = pem.str();
  return grpc::SslCredentials(options);
}

int Fail(std::ostream& err, const std::string& what,
         const grpc::Status& status) {
  return ReportRpcError(status, "worker: " + what, err);
}

}  // namespace

CLI::App* AddWorkerCommand(CLI::App& app, WorkerFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "worker", "Run one case of a dynderivd on this node (Slurm jobs run it)");
  cmd->add_option("--daemon", flags.daemon,
                  "Address of the daemon's worker service")
      ->required();
  cmd->add_option("--case", flags.case_id, "The case to run (c-000042)")
      ->required();
  cmd->add_option("--token-file", flags.token_file,
                  "File holding the job's worker token")
      ->required()
      ->type_name(kFileValue);
  cmd->add_option("--tls-ca", flags.tls_ca,
                  "PEM file of the CA that signed the daemon's certificate")
      ->type_name(kFileValue);
  cmd->add_option("--report-grace", flags.report_grace_s,
                  "Seconds to keep trying a daemon that is away (default "
                  "1800)")
      ->check(CLI::Range(1, 86400));
  cmd->footer(
      "Started by the daemon's batch scripts; see docs/slurm.md. Not for "
      "interactive use.");
  return cmd;
}

int RunWorker(const WorkerFlags& flags, std::ostream& err) {
  auto id = server::ParseCaseId(flags.case_id, "--case");
  if (!id.ok()) {
    err << "dynderiv worker: " << id.status().message() << "\n";
    return kExitBadRequest;
  }
  std::ifstream in(flags.token_file);
  std::string token;
  std::getline(in, token);
  token = std::string(absl::StripAsciiWhitespace(token));
  if (token.empty()) {
    err << "dynderiv worker: --token-file " << flags.token_file
        << ": cannot be read, or holds no token\n";
    return kExitBadRequest;
  }
  const std::chrono::seconds grace(flags.report_grace_s);
  auto channel = grpc::CreateChannel(flags.daemon, Credentials(flags.tls_ca));
  auto stub = v1::WorkerService::NewStub(channel);

  v1::StartRunRequest start;
  start.set_case_id(flags.case_id);
  if (const char* job = std::getenv("SLURM_JOB_ID")) start.set_job_id(job);
  start.set_host(HostName());
  v1::StartRunResponse run;
  grpc::Status status = CallWithRetry(
      [&](grpc::ClientContext& context) {
        return stub->StartRun(&context, start, &run);
      },
      token, grace);
  if (!status.ok()) return Fail(err, "StartRun", status);

  run::CancelToken cancel;
  g_cancel = &cancel;
  std::signal(SIGTERM, StopAtNextStep);
  std::signal(SIGINT, StopAtNextStep);

  server::CaseExecution e;
  e.case_id = *id;
  e.spec = run.spec();
  e.spec_hash = run.spec_hash();
  e.solver_version = run.solver_version();
  e.threads = e.max_threads = static_cast<int>(std::max(1u, run.threads()));
  e.max_cells = run.max_cells();
  e.uploaded_grid_dir = run.uploaded_grid_dir();
  e.checkpoint_path = run.checkpoint_path();
  e.resume = run.resume();
  CheckpointStep checkpoint;
  e.observers.push_back(&checkpoint);
  ReportingSink sink(*stub, flags.case_id, token, grace);
  server::RunRecorder recorder(sink, cancel);
  auto result = server::ExecuteCase(e, recorder, cancel);
  const absl::Status drained = sink.Drain();
  g_cancel = nullptr;
  if (!drained.ok() || !sink.failure().ok()) {
    // The daemon refused the record (the case was cancelled, or the job
    // replaced) or stayed away: nothing more to tell it.
    const grpc::Status refused = sink.failure();
    const int code = Fail(err, "Report", refused);
    return refused.error_code() == grpc::StatusCode::FAILED_PRECONDITION
               ? kExitCancelled
               : code;
  }

  v1::FinishRunRequest finish;
  finish.set_case_id(flags.case_id);
  if (result.ok()) {
    *finish.mutable_derivatives() = *std::move(result);
  } else if (absl::IsCancelled(result.status()) && g_signalled) {
    finish.set_interrupted_at_step(static_cast<uint32_t>(checkpoint.step()));
  } else {
    finish.set_failure(std::string(result.status().message()));
  }
  v1::FinishRunResponse done;
  status = CallWithRetry(
      [&](grpc::ClientContext& context) {
        return stub->FinishRun(&context, finish, &done);
      },
      token, grace);
  if (!status.ok()) return Fail(err, "FinishRun", status);
  // A signal asks the job to end: a non-zero exit says it did not finish.
  return finish.has_interrupted_at_step() ? kExitRetryLater : kExitOk;
}

}  // namespace dynderiv::client
