#include "server/case_scheduler.h"

#include <memory>

#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "server/server_log.h"
#include "server/spec_hash.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {

absl::Status CaseScheduler::Recover() {
  ASSIGN_OR_RETURN(auto stale, cases_.IdsInState(v1::RUNNING));
  for (int64_t id : stale) {
    if (executor_.Adopt(id)) {
      LogInfo(FormatCaseId(id),
              ": was running when the daemon stopped; still runs, followed");
      continue;
    }
    RETURN_IF_ERROR(cases_.Transition(id, v1::QUEUED).status());
    LogInfo(FormatCaseId(id),
            ": was running when the daemon stopped; queued to resume");
  }
  ASSIGN_OR_RETURN(auto queued, cases_.IdsInState(v1::QUEUED));
  for (int64_t id : queued) {
    ASSIGN_OR_RETURN(auto c, cases_.Get(id));
    queue_.Push(id, c.priority());
  }
  if (!queued.empty()) LogInfo(queued.size(), " queued cases recovered");
  return absl::OkStatus();
}

void CaseScheduler::SubmitAsync(const SubmitRequest& r, SubmitDone done) {
  if (draining_) {
    done(absl::UnavailableError(
        "the daemon is draining for a stop and accepts no new cases; retry "
        "after it restarts"));
    return;
  }
  if (r.priority < -100 || r.priority > 100) {
    done(InvalidField("priority", absl::StrCat(r.priority),
                      "must be in [-100, 100]"));
    return;
  }
  if (r.request_id.size() > 128) {
    done(InvalidField("request_id",
                      absl::StrCat(r.request_id.size(), " characters"),
                      "at most 128 are allowed"));
    return;
  }
  auto checked = CheckCase(r.spec, limits_);
  // The request's spec fields are "spec.…" on the wire.
  if (!checked.ok()) {
    done(PrefixFieldPaths(checked.status(), "spec"));
    return;
  }
  std::string spec_hash = CanonicalSpecHash(checked->canonical_bytes);
  auto existing = cases_.FindExisting(r.request_id, spec_hash, r.force);
  if (!existing.ok()) {
    done(existing.status());
    return;
  }
  if (*existing) {
    SubmitOutcome outcome;
    outcome.c = **std::move(existing);
    outcome.existing = true;
    done(std::move(outcome));
    return;
  }
  auto prepared = std::make_shared<spec::ResolvedCase>(*std::move(checked));
  const bool scheduled = validation_.TrySchedule(
      [this, r, prepared, spec_hash = std::move(spec_hash), done] {
        done(Admit(r, std::move(*prepared), spec_hash));
      });
  if (!scheduled) {
    done(draining_ ? absl::UnavailableError(
                         "the daemon is draining for a stop and accepts no new "
                         "cases; retry after it restarts")
                   : absl::ResourceExhaustedError(
                         "too many submissions are being validated; retry in a "
                         "moment"));
  }
}

absl::StatusOr<SubmitOutcome> CaseScheduler::Admit(
    const SubmitRequest& r, spec::ResolvedCase checked,
    const std::string& spec_hash) {
  auto validated = PrepareCase(std::move(checked), limits_);
  if (!validated.ok()) return PrefixFieldPaths(validated.status(), "spec");
  auto prepared =
      std::make_shared<spec::ResolvedCase>(std::move(validated->resolved));
  NewCase c;
  // What runs: the spec with its defaults applied (the case page and
  // GetCase show it; the worker resolves it again to the same case).
  c.spec = prepared->spec;
  c.spec_hash = spec_hash;
  c.request_id = r.request_id;
  c.priority = r.priority;
  c.owner = r.owner;
  c.force = r.force;
  c.index = std::move(validated->index);
  std::lock_guard<std::mutex> lock(admit_mu_);
  // A repeat of an accepted request is answered even when the queue is
  // full; only a new case needs room.
  c.may_insert = queue_.HasRoom();
  ASSIGN_OR_RETURN(auto outcome, cases_.Insert(c));
  if (!outcome.existing) {
    if (!c.may_insert) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "the queue is full (", queue_.capacity(),
          " cases waiting); retry later, or raise limits.max_queue"));
    }
    ASSIGN_OR_RETURN(auto id, ParseCaseId(outcome.c.id(), "id"));
    // Before the push: the worker that pops it takes the grid from here.
    prepared_.Put(id, std::move(prepared));
    queue_.Push(id, r.priority);
    hub_.Notify(id);
    LogInfo(outcome.c.id(), ": queued \"", r.spec.name(), "\" for ", r.owner,
            " (priority ", r.priority, "; grid of ", c.index.grid_cells,
            " cells built at submission)");
  }
  return outcome;
}

absl::StatusOr<v1::Case> CaseScheduler::Cancel(int64_t id,
                                               const Requester& who) {
  ASSIGN_OR_RETURN(auto c, cases_.Get(id));
  if (!who.admin && c.owner() != who.name) {
    return absl::PermissionDeniedError(
        absl::StrCat("case ", c.id(), " belongs to ", c.owner(),
                     "; cancelling another's case needs the admin role"));
  }
  ASSIGN_OR_RETURN(auto event, cases_.CancelIfQueued(id));
  if (event) {
    queue_.Remove(id);
    hub_.Notify(id);
  } else if (!executor_.Cancel(id, absl::StrCat("cancelled by ", who.name))) {
    // It finished between the two looks.
    auto now = cases_.Get(id);
    if (now.ok() && IsFinished(now->state())) {
      return absl::FailedPreconditionError(absl::StrCat(
          "case ", now->id(), " has already finished (",
          v1::CaseState_Name(now->state()), "); nothing to cancel"));
    }
  }
  LogInfo(c.id(), ": cancel requested by ", who.name);
  return cases_.Get(id);
}

}  // namespace dynderiv::server
