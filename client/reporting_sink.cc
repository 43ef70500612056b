#include "client/reporting_sink.h"

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace dynderiv::client {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kMaxQueued = 256;
constexpr auto kCallDeadline = std::chrono::seconds(30);

bool MayRecover(grpc::StatusCode code) {
  return code == grpc::StatusCode::UNAVAILABLE ||
         code == grpc::StatusCode::DEADLINE_EXCEEDED ||
         code == grpc::StatusCode::RESOURCE_EXHAUSTED ||
         code == grpc::StatusCode::ABORTED ||
         code == grpc::StatusCode::INTERNAL;
}

v1::ReportRequest ToReport(const server::RunRecordBatch& batch) {
  v1::ReportRequest r;
  for (const run::StepSample& s : batch.samples) {
    v1::WorkerSample* w = r.add_samples();
    w->set_step(static_cast<uint32_t>(s.step));
    w->set_t(s.t);
    w->mutable_channels()->insert(s.channels.begin(), s.channels.end());
  }
  for (const auto& [iteration, residual] : batch.residuals) {
    v1::WorkerResidual* w = r.add_residuals();
    w->set_iteration(static_cast<uint32_t>(iteration));
    w->set_residual(residual);
  }
  for (const v1::CaseEvent& e : batch.events) *r.add_events() = e;
  return r;
}

}  // namespace

grpc::Status CallWithRetry(
    const std::function<grpc::Status(grpc::ClientContext&)>& call,
    const std::string& token, std::chrono::seconds grace) {
  const Clock::time_point give_up = Clock::now() + grace;
  auto wait = std::chrono::milliseconds(200);
  for (;;) {
    grpc::ClientContext context;
    context.AddMetadata("authorization", absl::StrCat("Bearer ", token));
    context.set_deadline(std::chrono::system_clock::now() + kCallDeadline);
    // A daemon restarting is waited for, not failed at once.
    context.set_wait_for_ready(true);
    grpc::Status status = call(context);
    if (status.ok() || !MayRecover(status.error_code()) ||
        Clock::now() + wait > give_up) {
      return status;
    }
    std::this_thread::sleep_for(wait);
    wait = std::min(2 * wait, std::chrono::milliseconds(5000));
  }
}

ReportingSink::ReportingSink(v1::WorkerService::Stub& stub, std::string case_id,
                             std::string token, std::chrono::seconds grace)
    : stub_(stub),
      case_id_(std::move(case_id)),
      token_(std::move(token)),
      grace_(grace),
      sender_([this] { Send(); }) {}

ReportingSink::~ReportingSink() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  changed_.notify_all();
  sender_.join();
}

absl::Status ReportingSink::Record(server::RunRecordBatch batch) {
  std::unique_lock<std::mutex> lock(mu_);
  changed_.wait(lock,
                [&] { return !failure_.ok() || pending_.size() < kMaxQueued; });
  if (!failure_.ok()) {
    return absl::UnavailableError(
        absl::StrCat("the daemon does not take this run's record: ",
                     failure_.error_message()));
  }
  v1::ReportRequest r = ToReport(batch);
  r.set_case_id(case_id_);
  r.set_sequence(next_sequence_++);
  pending_.push_back(std::move(r));
  changed_.notify_all();
  return absl::OkStatus();
}

absl::Status ReportingSink::Drain() {
  std::unique_lock<std::mutex> lock(mu_);
  changed_.wait(lock, [&] {
    return !failure_.ok() || (pending_.empty() && !in_flight_);
  });
  if (!failure_.ok()) {
    return absl::UnavailableError(
        absl::StrCat("the daemon does not take this run's record: ",
                     failure_.error_message()));
  }
  return absl::OkStatus();
}

grpc::Status ReportingSink::failure() const {
  std::lock_guard<std::mutex> lock(mu_);
  return failure_;
}

void ReportingSink::Send() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    changed_.wait(lock, [&] { return closing_ || !pending_.empty(); });
    if (pending_.empty() || !failure_.ok()) {
      if (closing_) return;
      continue;
    }
    v1::ReportRequest request = pending_.front();
    in_flight_ = true;
    lock.unlock();
    grpc::Status status = CallWithRetry(
        [&](grpc::ClientContext& context) {
          v1::ReportResponse response;
          return stub_.Report(&context, request, &response);
        },
        token_, grace_);
    lock.lock();
    in_flight_ = false;
    if (status.ok()) {
      pending_.pop_front();
    } else {
      failure_ = status;
      pending_.clear();
    }
    changed_.notify_all();
  }
}

}  // namespace dynderiv::client
