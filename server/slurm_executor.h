#ifndef DYNDERIV_SERVER_SLURM_EXECUTOR_H_
#define DYNDERIV_SERVER_SLURM_EXECUTOR_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "dynderiv/v1/worker.pb.h"
#include "server/case_executor.h"
#include "server/case_queue.h"
#include "server/case_store.h"
#include "server/case_validation.h"
#include "server/cluster_job_store.h"
#include "server/event_hub.h"
#include "server/history_store.h"
#include "server/prepared_cases.h"
#include "server/slurm_client.h"
#include "server/slurm_options.h"

namespace dynderiv::server {

// Runs each queued case as a Slurm batch job: `dynderiv worker` on a
// compute node takes the case from the worker service, streams its record
// back and reports how it ended; this executor writes it all to the store.
// Jobs outlive the daemon: it keeps their ids (ClusterJobStore), and a
// restarted daemon follows them again (Adopt). A job that dies without an
// outcome is submitted again from its checkpoint up to retry_limit times.
class SlurmExecutor : public CaseExecutor {
 public:
  SlurmExecutor(CaseQueue& queue, CaseStore& cases, HistoryStore& history,
                ClusterJobStore& jobs, EventHub& hub, PreparedCases& prepared,
                SlurmClient& slurm, SlurmOptions options);
  ~SlurmExecutor() override;

  // The address the nodes reach the worker service at, once it listens.
  // REQUIRES: called before Start().
  void SetWorkerAddress(const std::string& address) {
    options_.worker_address = address;
  }
  bool Adopt(int64_t id) override;
  // REQUIRES: the worker address is set.
  void Start() override;
  bool Cancel(int64_t id, const std::string& reason) override;
  // Stops submitting and following; jobs keep running, and their cases
  // stay RUNNING for the next start to adopt.
  void Drain() override;
  void Join() override;
  size_t running() const override;

  // The worker service's calls, authenticated by the job's worker token
  // (UNAUTHENTICATED: unknown; PERMISSION_DENIED: another case's;
  // FAILED_PRECONDITION: the case no longer runs that job).
  absl::StatusOr<v1::StartRunResponse> StartRun(int64_t id,
                                                const std::string& token,
                                                const v1::StartRunRequest& r);
  absl::Status Report(int64_t id, const std::string& token,
                      const v1::ReportRequest& r);
  absl::Status FinishRun(int64_t id, const std::string& token,
                         const v1::FinishRunRequest& r);

  // Asks the controller about every followed job now (tests; the monitor
  // does it every poll_interval).
  void PollNow();

 private:
  struct Followed {
    ClusterJob job;
    bool ended = false;  // the case's outcome is recorded
    bool succeeded = false;
  };

  void Dispatch();
  void Monitor();
  void Poll();
  // Writes the job's files and submits it; the case is RUNNING. A refused
  // job fails the case; an unreachable controller is tried again.
  void SubmitJob(int64_t id, int attempt, const std::string& why);
  void JobEnded(int64_t id, const SlurmJobState& state);
  absl::Status Authenticate(int64_t id, const std::string& token,
                            const std::string& call);
  // The case's end (FAILED or CANCELLED, `why` its error or reason)
  // recorded as RecordOutcome does, and its job row dropped: the job is
  // over either way. A worker's own outcome (FinishRun) keeps the row
  // where the store refused it, and is written there.
  void EndCase(int64_t id, v1::CaseState state, const std::string& why);
  void Forget(int64_t id, bool remove_files);
  std::string CaseDir(int64_t id) const;
  bool Stopping() const;
  void Notice(int64_t id, const std::string& text);

  CaseQueue& queue_;
  CaseStore& cases_;
  HistoryStore& history_;
  ClusterJobStore& jobs_;
  EventHub& hub_;
  PreparedCases& prepared_;
  SlurmClient& slurm_;
  SlurmOptions options_;

  // Held while a report is written (Report); taken before mu_.
  std::mutex report_mu_;
  mutable std::mutex mu_;
  std::condition_variable changed_;
  std::map<int64_t, Followed> followed_;
  bool stopping_ = false;
  std::thread dispatcher_;
  std::thread monitor_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_SLURM_EXECUTOR_H_
