#include "server/cluster_job_store.h"

#include "solver/status/status_macros.h"

namespace dynderiv::server {

absl::Status ClusterJobStore::Put(const ClusterJob& j) {
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(
        auto stmt,
        db.Prepare("INSERT OR REPLACE INTO cluster_jobs (case_id, job_id, "
                   "attempt, token_digest, report_sequence, "
                   "interrupted_at_step) VALUES (?, ?, ?, ?, ?, ?)"));
    stmt->Bind(1, j.case_id)
        .Bind(2, j.job_id)
        .Bind(3, int64_t{j.attempt})
        .BindBlob(4, j.token_digest.data(), j.token_digest.size())
        .Bind(5, static_cast<int64_t>(j.report_sequence))
        .Bind(6, j.interrupted_at_step);
    return stmt->Run();
  });
}

absl::StatusOr<std::optional<ClusterJob>> ClusterJobStore::Get(
    int64_t case_id) {
  std::optional<ClusterJob> job;
  RETURN_IF_ERROR(pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(
        auto stmt,
        db.Prepare("SELECT job_id, attempt, token_digest, report_sequence, "
                   "interrupted_at_step FROM cluster_jobs WHERE case_id = ?"));
    stmt->Bind(1, case_id);
    ASSIGN_OR_RETURN(bool row, stmt->Step());
    if (!row) return absl::OkStatus();
    ClusterJob j;
    j.case_id = case_id;
    j.job_id = stmt->Text(0);
    j.attempt = static_cast<int>(stmt->Int(1));
    j.token_digest = stmt->Blob(2);
    j.report_sequence = static_cast<uint64_t>(stmt->Int(3));
    j.interrupted_at_step = stmt->Int(4);
    job = std::move(j);
    return absl::OkStatus();
  }));
  return job;
}

absl::Status ClusterJobStore::SetReportSequence(int64_t case_id,
                                                uint64_t sequence) {
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stmt, db.Prepare("UPDATE cluster_jobs SET "
                                           "report_sequence = ? WHERE "
                                           "case_id = ?"));
    stmt->Bind(1, static_cast<int64_t>(sequence)).Bind(2, case_id);
    return stmt->Run();
  });
}

absl::Status ClusterJobStore::SetInterrupted(int64_t case_id, int64_t step) {
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stmt, db.Prepare("UPDATE cluster_jobs SET "
                                           "interrupted_at_step = ? WHERE "
                                           "case_id = ?"));
    stmt->Bind(1, step).Bind(2, case_id);
    return stmt->Run();
  });
}

absl::Status ClusterJobStore::Remove(int64_t case_id) {
  return pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stmt,
                     db.Prepare("DELETE FROM cluster_jobs WHERE case_id = ?"));
    stmt->Bind(1, case_id);
    return stmt->Run();
  });
}

}  // namespace dynderiv::server
