#ifndef DYNDERIV_CLIENT_WORKER_COMMAND_H_
#define DYNDERIV_CLIENT_WORKER_COMMAND_H_

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

namespace dynderiv::client {

// Flags of `dynderiv worker --daemon ADDR --case ID --token-file FILE`.
struct WorkerFlags {
  std::string daemon;      // the worker service's address
  std::string case_id;     // c-000042
  std::string token_file;  // the job's worker token
  std::string tls_ca;      // PEM of the daemon's CA: use TLS
  int report_grace_s = 1800;
};

CLI::App* AddWorkerCommand(CLI::App& app, WorkerFlags& flags);

// Runs one case of a dynderivd on this node (the Slurm executor's batch
// jobs run it; docs/slurm.md): takes the case from the daemon's worker
// service, runs it with its record streamed back, and reports how it
// ended. SIGTERM (the time limit, preemption, scancel) stops it at the
// next step with a checkpoint, reported as such. Exit 0 once the outcome
// is delivered; 5 for a refused token; 6 when the daemon stayed away
// longer than the grace; 3 when the daemon stopped the run (the case was
// cancelled); 1 otherwise.
int RunWorker(const WorkerFlags& flags, std::ostream& err);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_WORKER_COMMAND_H_
