#include "server/case_store.h"

#include <google/protobuf/util/time_util.h>

#include <chrono>

#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "server/derivative_store.h"
#include "server/store_time.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

using google::protobuf::Timestamp;

constexpr const char* kCaseColumns =
    "id, spec, spec_hash, state, priority, submit_time, start_time, "
    "end_time, error, progress, owner";

absl::Status NotFound(int64_t id) {
  return absl::NotFoundError(
      absl::StrCat("case ", FormatCaseId(id), " does not exist"));
}

absl::Status Corrupt(int64_t id, absl::string_view what) {
  return absl::DataLossError(absl::StrCat("case ", FormatCaseId(id),
                                          ": stored ", what, " unreadable"));
}

// The row under `stmt` (columns kCaseColumns) plus its tags.
absl::StatusOr<v1::Case> ReadCase(Database& db, Statement& stmt) {
  v1::Case c;
  const int64_t id = stmt.Int(0);
  c.set_id(FormatCaseId(id));
  if (!c.mutable_spec()->ParseFromString(stmt.Blob(1))) {
    return Corrupt(id, "spec");
  }
  c.set_spec_hash(stmt.Text(2));
  c.set_state(static_cast<v1::CaseState>(stmt.Int(3)));
  c.set_priority(static_cast<int32_t>(stmt.Int(4)));
  *c.mutable_submit_time() = ToTimestamp(stmt.Double(5));
  if (!stmt.IsNull(6)) *c.mutable_start_time() = ToTimestamp(stmt.Double(6));
  if (!stmt.IsNull(7)) *c.mutable_end_time() = ToTimestamp(stmt.Double(7));
  c.set_error(stmt.Text(8));
  if (!stmt.IsNull(9) && !c.mutable_progress()->ParseFromString(stmt.Blob(9))) {
    return Corrupt(id, "progress");
  }
  c.set_owner(stmt.Text(10));
  ASSIGN_OR_RETURN(auto tags,
                   db.Prepare("SELECT tag FROM case_tags WHERE case_id = ?"));
  tags->Bind(1, id);
  for (;;) {
    ASSIGN_OR_RETURN(auto row, tags->Step());
    if (!row) break;
    c.add_tags(tags->Text(0));
  }
  return c;
}

absl::StatusOr<v1::Case> ReadCaseById(Database& db, int64_t id) {
  auto stmt = db.Prepare(
      absl::StrCat("SELECT ", kCaseColumns, " FROM cases WHERE id = ?"));
  if (!stmt.ok()) return stmt.status();
  (*stmt)->Bind(1, id);
  ASSIGN_OR_RETURN(auto row, (*stmt)->Step());
  if (!row) return NotFound(id);
  return ReadCase(db, **stmt);
}

// The first id of a query returning one id column, if any row.
absl::StatusOr<std::optional<int64_t>> FirstId(Statement& stmt) {
  ASSIGN_OR_RETURN(auto row, stmt.Step());
  if (!row) return std::optional<int64_t>();
  return std::optional<int64_t>(stmt.Int(0));
}

absl::StatusOr<v1::CaseEvent> AppendIn(Database& db, int64_t id,
                                       v1::CaseEvent event) {
  auto last = db.Prepare(
      "SELECT COALESCE(MAX(sequence), 0) FROM events WHERE case_id = ?");
  if (!last.ok()) return last.status();
  (*last)->Bind(1, id);
  if (auto row = (*last)->Step(); !row.ok()) return row.status();
  event.set_sequence(static_cast<uint64_t>((*last)->Int(0)) + 1);
  event.set_case_id(FormatCaseId(id));
  *event.mutable_time() = ToTimestamp(NowSeconds());
  const std::string bytes = event.SerializeAsString();
  auto insert = db.Prepare(
      "INSERT INTO events (case_id, sequence, event) VALUES (?, ?, ?)");
  if (!insert.ok()) return insert.status();
  (*insert)
      ->Bind(1, id)
      .Bind(2, static_cast<int64_t>(event.sequence()))
      .BindBlob(3, bytes.data(), bytes.size());
  RETURN_IF_ERROR((*insert)->Run());
  if (event.has_progress()) {
    const std::string progress = event.progress().SerializeAsString();
    ASSIGN_OR_RETURN(auto update,
                     db.Prepare("UPDATE cases SET progress = ? WHERE id = ?"));
    update->BindBlob(1, progress.data(), progress.size()).Bind(2, id);
    RETURN_IF_ERROR(update->Run());
  }
  return event;
}

absl::StatusOr<v1::CaseState> StateIn(Database& db, int64_t id) {
  ASSIGN_OR_RETURN(auto stmt,
                   db.Prepare("SELECT state FROM cases WHERE id = ?"));
  stmt->Bind(1, id);
  ASSIGN_OR_RETURN(auto row, stmt->Step());
  if (!row) return NotFound(id);
  return static_cast<v1::CaseState>(stmt->Int(0));
}

absl::StatusOr<v1::CaseEvent> TransitionIn(Database& db, int64_t id,
                                           v1::CaseState to,
                                           const std::string& error) {
  const double now = NowSeconds();
  // ?2 is the time: the start of a run, the end of a finished one; a
  // requeued case has neither until it runs again.
  const char* sql =
      to == v1::RUNNING
          ? "UPDATE cases SET state = ?1, start_time = ?2, end_time = NULL, "
            "error = ?3 WHERE id = ?4"
      : to == v1::QUEUED
          ? "UPDATE cases SET state = ?1, start_time = NULL, end_time = NULL, "
            "error = ?3 WHERE id = ?4 AND ?2 IS NOT NULL"
          : "UPDATE cases SET state = ?1, end_time = ?2, error = ?3 WHERE id = "
            "?4";
  ASSIGN_OR_RETURN(auto stmt, db.Prepare(sql));
  stmt->Bind(1, int64_t{to}).Bind(2, now).Bind(3, error).Bind(4, id);
  RETURN_IF_ERROR(stmt->Run());
  if (db.Changes() == 0) return NotFound(id);
  v1::CaseEvent event;
  event.set_state(to);
  return AppendIn(db, id, event);
}

// The case a submission repeats: the one with its request id, else
// (unless forced) a queued, running or succeeded case of the same spec.
absl::StatusOr<std::optional<int64_t>> ExistingId(Database& db,
                                                  const std::string& request_id,
                                                  const std::string& spec_hash,
                                                  bool force) {
  if (!request_id.empty()) {
    ASSIGN_OR_RETURN(auto stmt,
                     db.Prepare("SELECT id FROM cases WHERE request_id = ?"));
    stmt->Bind(1, request_id);
    auto id = FirstId(*stmt);
    if (!id.ok() || id->has_value()) return id;
  }
  if (force) return std::optional<int64_t>();
  auto stmt = db.Prepare(
      "SELECT id FROM cases WHERE spec_hash = ? AND state IN (?, ?, ?) "
      "ORDER BY id LIMIT 1");
  if (!stmt.ok()) return stmt.status();
  (*stmt)
      ->Bind(1, spec_hash)
      .Bind(2, int64_t{v1::QUEUED})
      .Bind(3, int64_t{v1::RUNNING})
      .Bind(4, int64_t{v1::SUCCEEDED});
  return FirstId(**stmt);
}

}  // namespace

bool IsFinished(v1::CaseState state) {
  return state == v1::SUCCEEDED || state == v1::FAILED ||
         state == v1::CANCELLED;
}

absl::StatusOr<SubmitOutcome> CaseStore::Insert(const NewCase& c) {
  SubmitOutcome outcome;
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto existing,
                     ExistingId(db, c.request_id, c.spec_hash, c.force));
    if (existing) {
      ASSIGN_OR_RETURN(auto found, ReadCaseById(db, *existing));
      outcome.c = std::move(found);
      outcome.existing = true;
      return absl::OkStatus();
    }
    if (!c.may_insert) return absl::OkStatus();
    const std::string spec = c.spec.SerializeAsString();
    auto insert = db.Prepare(
        "INSERT INTO cases (name, spec, spec_hash, request_id, state, "
        "priority, owner, submit_time, geometry_family, motion, mach, "
        "alpha_deg, reduced_frequency, amplitude_deg, cg_x_fraction, "
        "grid_cells, flow_model, time_method, sa_compressibility) VALUES (?, "
        "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!insert.ok()) return insert.status();
    Statement& st = **insert;
    st.Bind(1, c.spec.name())
        .BindBlob(2, spec.data(), spec.size())
        .Bind(3, c.spec_hash);
    if (c.request_id.empty()) {
      st.BindNull(4);
    } else {
      st.Bind(4, c.request_id);
    }
    st.Bind(5, int64_t{v1::QUEUED})
        .Bind(6, int64_t{c.priority})
        .Bind(7, c.owner)
        .Bind(8, NowSeconds())
        .Bind(9, int64_t{c.index.family})
        .Bind(10, c.index.motion)
        .Bind(11, c.index.mach)
        .Bind(12, c.index.alpha_deg)
        .Bind(13, c.index.reduced_frequency)
        .Bind(14, c.index.amplitude_deg)
        .Bind(15, c.index.cg_x_fraction)
        .Bind(16, c.index.grid_cells)
        .Bind(17, int64_t{c.index.flow_model})
        .Bind(18, int64_t{c.index.time_method})
        .Bind(19, int64_t{c.index.sa_compressibility_correction});
    RETURN_IF_ERROR(st.Run());
    const int64_t id = db.LastInsertId();
    for (const std::string& tag : c.spec.tags()) {
      auto t = db.Prepare(
          "INSERT OR IGNORE INTO case_tags (case_id, tag) VALUES (?, ?)");
      if (!t.ok()) return t.status();
      (*t)->Bind(1, id).Bind(2, tag);
      RETURN_IF_ERROR((*t)->Run());
    }
    for (const auto& [name, value] : c.index.geometry_parameters) {
      auto p = db.Prepare(
          "INSERT INTO geometry_parameters (case_id, name, value) VALUES "
          "(?, ?, ?)");
      if (!p.ok()) return p.status();
      (*p)->Bind(1, id).Bind(2, name).Bind(3, value);
      RETURN_IF_ERROR((*p)->Run());
    }
    v1::CaseEvent event;
    event.set_state(v1::QUEUED);
    ASSIGN_OR_RETURN(auto logged, AppendIn(db, id, event));
    outcome.event = std::move(logged);
    ASSIGN_OR_RETURN(auto stored, ReadCaseById(db, id));
    outcome.c = std::move(stored);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return outcome;
}

absl::StatusOr<std::optional<v1::Case>> CaseStore::FindExisting(
    const std::string& request_id, const std::string& spec_hash, bool force) {
  std::optional<v1::Case> c;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto id, ExistingId(db, request_id, spec_hash, force));
    if (!id) return absl::OkStatus();
    ASSIGN_OR_RETURN(auto found, ReadCaseById(db, *id));
    c = std::move(found);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return c;
}

absl::StatusOr<v1::Case> CaseStore::Get(int64_t id) {
  v1::Case c;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto found, ReadCaseById(db, id));
    c = std::move(found);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return c;
}

absl::StatusOr<v1::ListCasesResponse> CaseStore::List(
    const v1::ListCasesRequest& r, uint32_t page_size) {
  // The SQL varies with the filters present; every value is bound.
  std::string sql =
      absl::StrCat("SELECT ", kCaseColumns, " FROM cases WHERE id > ?");
  if (r.states_size() > 0) {
    sql += " AND state IN (";
    for (int i = 0; i < r.states_size(); ++i) sql += i ? ", ?" : "?";
    sql += ")";
  }
  for (int i = 0; i < r.tags_size(); ++i) {
    sql += " AND id IN (SELECT case_id FROM case_tags WHERE tag = ?)";
  }
  if (!r.name_contains().empty()) sql += " AND instr(name, ?) > 0";
  sql += " ORDER BY id LIMIT ?";
  int64_t after = 0;
  if (!r.page_token().empty()) {
    ASSIGN_OR_RETURN(auto id, ParseCaseId(r.page_token(), "page_token"));
    after = id;
  }
  v1::ListCasesResponse response;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto stmt, db.Prepare(sql));
    int n = 1;
    stmt->Bind(n++, after);
    for (int state : r.states()) stmt->Bind(n++, int64_t{state});
    for (const std::string& tag : r.tags()) stmt->Bind(n++, tag);
    if (!r.name_contains().empty()) stmt->Bind(n++, r.name_contains());
    // One more than a page tells whether another page follows.
    stmt->Bind(n++, int64_t{page_size} + 1);
    for (;;) {
      ASSIGN_OR_RETURN(auto row, stmt->Step());
      if (!row) break;
      if (response.cases_size() == static_cast<int>(page_size)) {
        response.set_next_page_token(response.cases().rbegin()->id());
        break;
      }
      ASSIGN_OR_RETURN(auto c, ReadCase(db, *stmt));
      *response.add_cases() = std::move(c);
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return response;
}

absl::StatusOr<std::vector<int64_t>> CaseStore::IdsInState(
    v1::CaseState state) {
  std::vector<int64_t> ids;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(
        "SELECT id FROM cases WHERE state = ? ORDER BY priority DESC, id");
    if (!stmt.ok()) return stmt.status();
    (*stmt)->Bind(1, int64_t{state});
    for (;;) {
      ASSIGN_OR_RETURN(bool row, (*stmt)->Step());
      if (!row) break;
      ids.push_back((*stmt)->Int(0));
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return ids;
}

absl::StatusOr<v1::CaseEvent> CaseStore::Transition(int64_t id,
                                                    v1::CaseState to,
                                                    const std::string& error) {
  v1::CaseEvent event;
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto e, TransitionIn(db, id, to, error));
    event = std::move(e);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return event;
}

absl::StatusOr<v1::CaseEvent> CaseStore::Succeed(
    int64_t id, const v1::GetDerivativesResponse& derivatives) {
  v1::CaseEvent event;
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    RETURN_IF_ERROR(WriteDerivatives(db, id, derivatives));
    ASSIGN_OR_RETURN(auto e, TransitionIn(db, id, v1::SUCCEEDED, ""));
    event = std::move(e);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return event;
}

absl::StatusOr<std::optional<v1::CaseEvent>> CaseStore::StartIfQueued(
    int64_t id) {
  std::optional<v1::CaseEvent> event;
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto state, StateIn(db, id));
    if (state != v1::QUEUED) return absl::OkStatus();
    ASSIGN_OR_RETURN(auto e, TransitionIn(db, id, v1::RUNNING, ""));
    event = std::move(e);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return event;
}

absl::StatusOr<std::optional<v1::CaseEvent>> CaseStore::CancelIfQueued(
    int64_t id) {
  std::optional<v1::CaseEvent> event;
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto found, StateIn(db, id));
    const v1::CaseState state = found;
    if (IsFinished(state)) {
      return absl::FailedPreconditionError(
          absl::StrCat("case ", FormatCaseId(id), " has already finished (",
                       v1::CaseState_Name(state), "); nothing to cancel"));
    }
    if (state == v1::QUEUED) {
      ASSIGN_OR_RETURN(auto e, TransitionIn(db, id, v1::CANCELLED,
                                            "cancelled while queued"));
      event = std::move(e);
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return event;
}

absl::StatusOr<v1::CaseEvent> CaseStore::Append(int64_t id,
                                                v1::CaseEvent event) {
  absl::Status s = pool_.Write([&](Database& db) -> absl::Status {
    ASSIGN_OR_RETURN(auto e, AppendIn(db, id, std::move(event)));
    event = std::move(e);
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return event;
}

absl::StatusOr<std::vector<v1::CaseEvent>> CaseStore::EventsAfter(
    int64_t id, uint64_t after_sequence, int limit) {
  std::vector<v1::CaseEvent> events;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(
        "SELECT event FROM events WHERE case_id = ? AND sequence > ? ORDER BY "
        "sequence LIMIT ?");
    if (!stmt.ok()) return stmt.status();
    (*stmt)
        ->Bind(1, id)
        .Bind(2, static_cast<int64_t>(after_sequence))
        .Bind(3, int64_t{limit});
    for (;;) {
      ASSIGN_OR_RETURN(bool row, (*stmt)->Step());
      if (!row) break;
      if (!events.emplace_back().ParseFromString((*stmt)->Blob(0))) {
        return Corrupt(id, "event");
      }
    }
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return events;
}

absl::StatusOr<uint64_t> CaseStore::LastSequence(int64_t id) {
  uint64_t last = 0;
  absl::Status s = pool_.Read([&](Database& db) -> absl::Status {
    auto stmt = db.Prepare(
        "SELECT COALESCE(MAX(sequence), 0) FROM events WHERE case_id = ?");
    if (!stmt.ok()) return stmt.status();
    (*stmt)->Bind(1, id);
    RETURN_IF_ERROR((*stmt)->Step().status());
    last = static_cast<uint64_t>((*stmt)->Int(0));
    return absl::OkStatus();
  });
  if (!s.ok()) return s;
  return last;
}

}  // namespace dynderiv::server
