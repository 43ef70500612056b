#ifndef DYNDERIV_CLIENT_REPORTING_SINK_H_
#define DYNDERIV_CLIENT_REPORTING_SINK_H_

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "absl/status/status.h"
#include "dynderiv/v1/worker.grpc.pb.h"
#include "server/run_record.h"

namespace dynderiv::client {

// Calls `call` (one RPC, given a fresh context) until it succeeds, fails
// for good, or the daemon has been away for `grace`: UNAVAILABLE,
// DEADLINE_EXCEEDED, RESOURCE_EXHAUSTED, ABORTED and INTERNAL (a daemon
// restarting, or its store short of space) are tried again with a growing
// wait; anything else is final.
grpc::Status CallWithRetry(
    const std::function<grpc::Status(grpc::ClientContext&)>& call,
    const std::string& token, std::chrono::seconds grace);

// The worker's sink: each batch becomes a Report call to the daemon,
// sent in order by one thread with one call in flight, so the run goes on
// computing while a batch travels or the daemon restarts. A refusal (the
// token, the case no longer running) or a daemon away for longer than the
// grace fails the sink, which stops the run.
class ReportingSink : public server::RunRecordSink {
 public:
  ReportingSink(v1::WorkerService::Stub& stub, std::string case_id,
                std::string token, std::chrono::seconds grace);
  ~ReportingSink() override;

  // Queues the batch (waiting while 256 are queued); the sink's failure,
  // once it has failed.
  absl::Status Record(server::RunRecordBatch batch) override;
  // Waits until every queued batch is answered; the sink's failure.
  absl::Status Drain();
  // The gRPC status that failed the sink (OK while it has not).
  grpc::Status failure() const;

 private:
  void Send();

  v1::WorkerService::Stub& stub_;
  const std::string case_id_;
  const std::string token_;
  const std::chrono::seconds grace_;
  mutable std::mutex mu_;
  std::condition_variable changed_;
  std::deque<v1::ReportRequest> pending_;
  bool in_flight_ = false;
  uint64_t next_sequence_ = 1;
  grpc::Status failure_;
  bool closing_ = false;
  std::thread sender_;
};

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_REPORTING_SINK_H_
