#include "server/run_recorder.h"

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

void RunRecorder::Fail(const absl::Status& s) {
  if (s.ok() || !status_.ok()) return;
  status_ = s;
  stop_.Cancel();
}

void RunRecorder::Publish(v1::CaseEvent event) {
  if (!status_.ok()) return;
  RunRecordBatch batch;
  batch.events.push_back(std::move(event));
  Fail(sink_.Record(std::move(batch)));
}

void RunRecorder::Flush() {
  if (!status_.ok()) return;
  RunRecordBatch batch;
  batch.samples = std::move(samples_);
  batch.residuals = std::move(residuals_);
  samples_.clear();
  residuals_.clear();
  last_flush_ = Clock::now();
  if (progress_pending_) {
    v1::CaseEvent event;
    *event.mutable_progress() = progress_;
    batch.events.push_back(std::move(event));
    progress_pending_ = false;
    last_progress_ = Clock::now();
  }
  if (!batch.empty()) Fail(sink_.Record(std::move(batch)));
}

void RunRecorder::OnIteration(int iteration, double residual,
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

void RunRecorder::OnStep(const run::StepSample& sample) {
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

void RunRecorder::OnProgress(const run::RunProgress& p) {
  progress_.set_step(p.step);
  progress_.set_total_steps(p.max_steps);
  progress_.set_cycle(p.cycle);
  progress_.set_percent(p.percent);
  progress_.set_eta_seconds(p.eta_s);
  (*progress_.mutable_coefficients())["residual"] = p.residual;
  progress_pending_ = true;
  if (Clock::now() - last_progress_ > kProgressInterval) Flush();
}

void RunRecorder::OnCycle(int /*cycle*/, const ident::IdentificationResult& r) {
  Flush();
  v1::CaseEvent event;
  DerivativeContext context = context_;
  *context.provenance.mutable_time() =
      google::protobuf::util::TimeUtil::GetCurrentTime();
  *event.mutable_derivatives() = DerivativesResponse(r, {}, {}, context);
  Publish(std::move(event));
}

void RunRecorder::OnCheckpoint(int /*step*/) { Flush(); }

void RunRecorder::Message(const std::string& text) {
  v1::CaseEvent event;
  event.set_message(text);
  Publish(std::move(event));
}

absl::Status RunRecorder::Finish() {
  Flush();
  return status_;
}

}  // namespace dynderiv::server
