#include "server/store_recorder.h"

#include <google/protobuf/util/time_util.h>

#include "absl/strings/str_cat.h"
#include "server/derivative_proto.h"
#include "solver/run/history_channels.h"

namespace dynderiv::server {
namespace {

// Batching: the store sees a transaction per batch, not per step, and a
// watcher sees at most a few progress events a second.
constexpr size_t kMaxBatch = 256;
constexpr auto kFlushInterval = std::chrono::milliseconds(500);
constexpr auto kProgressInterval = std::chrono::milliseconds(200);

}  // namespace

StoreRecorder::StoreRecorder(int64_t case_id, CaseStore& cases,
                             HistoryStore& history, EventHub& hub,
                             run::CancelToken& stop)
    : case_id_(case_id),
      cases_(cases),
      history_(history),
      hub_(hub),
      stop_(stop) {}

void StoreRecorder::Fail(const absl::Status& s) {
  if (s.ok() || !status_.ok()) return;
  status_ = s;
  stop_.Cancel();
}

void StoreRecorder::Publish(v1::CaseEvent event) {
  if (!status_.ok()) return;
  auto logged = cases_.Append(case_id_, std::move(event));
  if (!logged.ok()) return Fail(logged.status());
  hub_.Notify(case_id_);
}

void StoreRecorder::Flush() {
  if (!status_.ok()) return;
  Fail(history_.Append(case_id_, samples_));
  samples_.clear();
  Fail(history_.AppendResiduals(case_id_, residuals_));
  residuals_.clear();
  last_flush_ = Clock::now();
  if (progress_pending_) {
    v1::CaseEvent event;
    *event.mutable_progress() = progress_;
    progress_pending_ = false;
    last_progress_ = Clock::now();
    Publish(std::move(event));
  }
}

void StoreRecorder::OnIteration(int iteration, double residual,
                                const loads::Coefficients& c) {
  // Rotary cases solve twice; the store numbers iterations through.
  residuals_.emplace_back(++residual_count_, residual);
  progress_.set_inner_iterations(iteration);
  (*progress_.mutable_coefficients())["CN"] = c.CN;
  (*progress_.mutable_coefficients())["CA"] = c.CA;
  (*progress_.mutable_coefficients())["Cm"] = c.Cm;
  (*progress_.mutable_coefficients())["residual"] = residual;
  progress_pending_ = true;
  if (residuals_.size() >= kMaxBatch ||
      Clock::now() - last_progress_ > kProgressInterval) {
    Flush();
  }
}

void StoreRecorder::OnStep(const run::StepSample& sample) {
  samples_.push_back(sample);
  for (const char* name :
       {run::channel::kCN, run::channel::kCA, run::channel::kCm,
        run::channel::kAlphaDeg, run::channel::kThetaDeg}) {
    auto it = sample.channels.find(name);
    if (it != sample.channels.end()) {
      (*progress_.mutable_coefficients())[name] = it->second;
    }
  }
  if (auto it = sample.channels.find(run::channel::kResidualDrop);
      it != sample.channels.end()) {
    progress_.set_inner_residual_drop(it->second);
  }
  if (auto it = sample.channels.find(run::channel::kInnerIterations);
      it != sample.channels.end()) {
    progress_.set_inner_iterations(static_cast<uint32_t>(it->second));
  }
  if (samples_.size() >= kMaxBatch ||
      Clock::now() - last_flush_ > kFlushInterval)
    Flush();
}

void StoreRecorder::OnProgress(const run::RunProgress& p) {
  progress_.set_step(p.step);
  progress_.set_total_steps(p.max_steps);
  progress_.set_cycle(p.cycle);
  progress_.set_percent(p.percent);
  progress_.set_eta_seconds(p.eta_s);
  (*progress_.mutable_coefficients())["residual"] = p.residual;
  progress_pending_ = true;
  if (Clock::now() - last_progress_ > kProgressInterval) Flush();
}

void StoreRecorder::OnCycle(int /*cycle*/,
                            const ident::IdentificationResult& r) {
  Flush();
  v1::CaseEvent event;
  DerivativeContext context = context_;
  *context.provenance.mutable_time() =
      google::protobuf::util::TimeUtil::GetCurrentTime();
  *event.mutable_derivatives() = DerivativesResponse(r, {}, {}, context);
  Publish(std::move(event));
}

void StoreRecorder::OnCheckpoint(int /*step*/) { Flush(); }

void StoreRecorder::Message(const std::string& text) {
  v1::CaseEvent event;
  event.set_message(text);
  Publish(std::move(event));
}

absl::Status StoreRecorder::Finish() {
  Flush();
  return status_;
}

}  // namespace dynderiv::server
