#include "server/stream_reactors.h"

#include "server/grpc_status.h"

namespace dynderiv::server {
namespace {
constexpr int kEventBatch = 64;
}  // namespace

WatchReactor::WatchReactor(CaseStore& cases, EventHub& hub, int64_t id,
                           uint64_t after_sequence, bool finished)
    : cases_(cases),
      hub_(hub),
      id_(id),
      cursor_(after_sequence),
      final_state_logged_(finished) {
  token_ = hub_.Subscribe(id_, [this] { Pump(); });
  Pump();
}

void WatchReactor::Pump() {
  const v1::CaseEvent* write = nullptr;
  std::optional<grpc::Status> finish;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (writing_ || finished_) return;
    if (pending_.empty()) {
      auto events = cases_.EventsAfter(id_, cursor_, kEventBatch);
      if (!events.ok()) {
        finish = ToGrpcStatus(events.status());
      } else {
        for (auto& e : *events) pending_.push_back(std::move(e));
      }
    }
    if (!finish && pending_.empty() && final_state_logged_) {
      finish = grpc::Status::OK;
    }
    if (finish) {
      finished_ = true;
    } else if (!pending_.empty()) {
      const v1::CaseEvent& next = pending_.front();
      cursor_ = next.sequence();
      if (next.has_state() && IsFinished(next.state())) {
        final_state_logged_ = true;
      }
      writing_ = true;
      write = &next;
    }
  }
  if (finish) {
    Finish(*finish);
  } else if (write != nullptr) {
    StartWrite(write);
  }
}

void WatchReactor::OnWriteDone(bool ok) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    pending_.pop_front();
    // The client went away; OnCancel or OnDone follows.
    if (!ok) {
      if (finished_) return;
      finished_ = true;
    }
  }
  if (!ok) {
    Finish(grpc::Status(grpc::StatusCode::UNAVAILABLE, "write failed"));
    return;
  }
  Pump();
}

void WatchReactor::OnCancel() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return;
    finished_ = true;
  }
  Finish(grpc::Status::CANCELLED);
}

void WatchReactor::OnDone() {
  hub_.Unsubscribe(token_);
  delete this;
}

HistoryReactor::HistoryReactor(HistoryStore& history, int64_t id,
                               std::vector<std::string> channels,
                               uint64_t from_step, uint32_t stride,
                               uint32_t chunk_size)
    : history_(history),
      id_(id),
      channels_(std::move(channels)),
      next_step_(static_cast<int64_t>(from_step)),
      stride_(stride),
      chunk_size_(chunk_size) {
  Next();
}

void HistoryReactor::Next() {
  if (next_step_ < 0) {
    Finish(grpc::Status::OK);
    return;
  }
  auto slice = history_.Read(id_, channels_, static_cast<uint64_t>(next_step_),
                             stride_, chunk_size_);
  if (!slice.ok()) {
    Finish(ToGrpcStatus(slice.status()));
    return;
  }
  // An empty history still answers with one empty chunk naming the
  // channels, so a reader learns them.
  if (slice->steps.empty() && sent_any_) {
    Finish(grpc::Status::OK);
    return;
  }
  chunk_.Clear();
  for (uint64_t step : slice->steps) chunk_.add_steps(step);
  for (size_t c = 0; c < slice->channels.size(); ++c) {
    auto* channel = chunk_.add_channels();
    channel->set_name(slice->channels[c]);
    channel->mutable_values()->Assign(slice->columns[c].begin(),
                                      slice->columns[c].end());
  }
  next_step_ = slice->next_step;
  sent_any_ = true;
  StartWrite(&chunk_);
}

void HistoryReactor::OnWriteDone(bool ok) {
  if (!ok) {
    Finish(grpc::Status(grpc::StatusCode::UNAVAILABLE, "write failed"));
    return;
  }
  Next();
}

}  // namespace dynderiv::server
