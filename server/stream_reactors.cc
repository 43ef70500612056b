#include "server/stream_reactors.h"

#include <utility>

#include "server/grpc_status.h"
#include "server/server_log.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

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

UploadGridReactor::UploadGridReactor(grpc::CallbackServerContext* context,
                                     GridStore& grids, Principal who,
                                     GridUploadLimits limits,
                                     v1::Grid* response)
    : context_(context),
      grids_(grids),
      who_(std::move(who)),
      limits_(limits),
      response_(response) {
  StartRead(&request_);
}

absl::Status UploadGridReactor::Take() {
  if (request_.has_header()) {
    if (upload_ != nullptr) {
      return InvalidField("header", request_.header().name(),
                          "comes once, in the first message");
    }
    ASSIGN_OR_RETURN(
        upload_, GridUpload::Begin(request_.header(), grids_.dir(), limits_));
    return absl::OkStatus();
  }
  if (upload_ == nullptr) {
    return InvalidField("part", request_.has_chunk() ? "chunk" : "(none)",
                        "the first message must be the header");
  }
  if (!request_.has_chunk()) {
    return InvalidField("part", "(none)",
                        "a message after the header "
                        "carries a chunk of the file");
  }
  return upload_->Append(request_.chunk());
}

absl::Status UploadGridReactor::Complete() {
  if (context_->IsCancelled()) {
    return absl::CancelledError("the upload was cancelled; nothing stored");
  }
  if (upload_ == nullptr) {
    return InvalidField("header", "(none)",
                        "the stream ended before the header");
  }
  ASSIGN_OR_RETURN(CheckedGridFile file, upload_->Finish());
  ASSIGN_OR_RETURN(*response_, grids_.Add(file, who_));
  LogInfo("grid ", response_->sha256(), " (\"", file.header.name(), "\", ",
          file.cells, " cells) ",
          response_->existing() ? "uploaded again by " : "stored for ",
          who_.name);
  return absl::OkStatus();
}

void UploadGridReactor::OnReadDone(bool ok) {
  if (!ok) {
    // The client has sent everything (or gone): the upload is judged whole.
    const absl::Status done = Complete();
    upload_.reset();
    Finish(ToGrpcStatus(done));
    return;
  }
  if (absl::Status taken = Take(); !taken.ok()) {
    upload_.reset();
    Finish(ToGrpcStatus(taken));
    return;
  }
  StartRead(&request_);
}

}  // namespace dynderiv::server
