#ifndef DYNDERIV_SERVER_SLURM_OPTIONS_H_
#define DYNDERIV_SERVER_SLURM_OPTIONS_H_

#include <chrono>
#include <string>
#include <vector>

#include "server/case_validation.h"
#include "server/job_time_limit.h"

namespace dynderiv::server {

// The "slurm" part of the daemon config (deploy/dynderivd.example.json,
// docs/slurm.md).
struct SlurmOptions {
  std::string partition;  // each: "" leaves the cluster's default
  std::string account;
  std::string qos;
  std::vector<std::string> extra_sbatch_args;
  // CPUs per task: the solver threads of a case.
  int cpus_per_task = 1;
  TimeLimitPolicy time_limit;
  // New jobs for a case whose job died (node failure, preemption, time
  // limit) before the case ends FAILED.
  int retry_limit = 2;
  // A job cancelled outside the daemon (scancel): false ends the case
  // CANCELLED, true requeues it like a job that died.
  bool requeue_on_external_cancel = false;
  // How often the daemon asks the controller about its jobs (one squeue
  // for all of them): only to notice jobs that died, since workers report
  // everything else as it happens.
  std::chrono::milliseconds poll_interval = std::chrono::seconds(30);
  // Jobs of this daemon in the cluster at once; more cases wait QUEUED.
  int max_jobs = 100;
  // The dynderiv CLI as the nodes run it, and the address of the
  // daemon's worker service they connect to ("": the address it is bound
  // to, right for a one-node cluster).
  std::string worker_command = "dynderiv";
  std::string worker_address;
  // With TLS (the daemon's tls.cert and tls.key serve the worker service
  // too): the PEM the workers check the daemon's certificate against, as
  // the nodes see it ("": tls.cert itself, right for a self-signed one).
  std::string worker_tls_ca;
  // How long a worker goes on trying to reach a daemon that is away.
  std::chrono::seconds report_grace = std::chrono::minutes(30);
  // Where the worker service listens (apart from the user service). Keep
  // it fixed: running jobs hold the address, and reach a restarted daemon
  // only at the same one (port 0 picks a new port at every start).
  std::string worker_listen = "127.0.0.1:50052";

  // Set by the daemon, not the config: the data directory shared with the
  // nodes (data_dir/cases/<id>/ holds the job's script, token, output and
  // checkpoint), the limits and the version.
  std::string data_dir;
  CaseLimits limits;
  std::string solver_version;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SLURM_OPTIONS_H_
