#ifndef DYNDERIV_SERVER_STREAM_REACTORS_H_
#define DYNDERIV_SERVER_STREAM_REACTORS_H_

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "dynderiv/v1/service.pb.h"
#include "server/case_store.h"
#include "server/event_hub.h"
#include "server/grid_store.h"
#include "server/grid_upload.h"
#include "server/history_store.h"
#include "server/token_auth.h"

namespace dynderiv::server {

// A stream that only ends with an error, for a request refused up front.
template <typename T>
class RefusedStream : public grpc::ServerWriteReactor<T> {
 public:
  explicit RefusedStream(const grpc::Status& status) { this->Finish(status); }
  void OnDone() override { delete this; }
};

// WatchCase: the case's event log from a cursor, then each new event as
// the hub announces it, until the case's final state has been sent. The
// log is read from the store, so a slow reader or a reconnect loses
// nothing. gRPC calls are made outside the reactor's lock (their
// reactions may run on another thread at once).
class WatchReactor : public grpc::ServerWriteReactor<v1::CaseEvent> {
 public:
  // REQUIRES: the case exists; `finished`: it had already finished.
  WatchReactor(CaseStore& cases, EventHub& hub, int64_t id,
               uint64_t after_sequence, bool finished);

  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  void Pump();

  CaseStore& cases_;
  EventHub& hub_;
  const int64_t id_;
  uint64_t token_ = 0;
  std::mutex mu_;
  uint64_t cursor_;
  std::deque<v1::CaseEvent> pending_;
  bool writing_ = false;
  bool finished_ = false;
  // The final state is in the log: finish once it has been written.
  bool final_state_logged_;
};

// GetTimeHistory: the samples in chunks, each read from the store when
// the previous one has been written.
class HistoryReactor : public grpc::ServerWriteReactor<v1::TimeHistoryChunk> {
 public:
  HistoryReactor(HistoryStore& history, int64_t id,
                 std::vector<std::string> channels, uint64_t from_step,
                 uint32_t stride, uint32_t chunk_size);
  void OnWriteDone(bool ok) override;
  void OnDone() override { delete this; }

 private:
  void Next();

  HistoryStore& history_;
  const int64_t id_;
  const std::vector<std::string> channels_;
  int64_t next_step_;
  const uint32_t stride_;
  const uint32_t chunk_size_;
  bool sent_any_ = false;
  v1::TimeHistoryChunk chunk_;
};

// UploadGrid: the header, then each chunk appended as it arrives
// (GridUpload), and the grid stored only once the stream has ended whole.
// The first error finishes the call; the upload's temporary file goes with
// the reactor.
class UploadGridReactor
    : public grpc::ServerReadReactor<v1::UploadGridRequest> {
 public:
  UploadGridReactor(grpc::CallbackServerContext* context, GridStore& grids,
                    Principal who, GridUploadLimits limits, v1::Grid* response);
  void OnReadDone(bool ok) override;
  void OnDone() override { delete this; }

 private:
  absl::Status Take();
  absl::Status Complete();

  grpc::CallbackServerContext* context_;
  GridStore& grids_;
  const Principal who_;
  const GridUploadLimits limits_;
  v1::Grid* response_;
  v1::UploadGridRequest request_;
  std::unique_ptr<GridUpload> upload_;
};

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_STREAM_REACTORS_H_
