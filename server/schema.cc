#include "server/schema.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/case_index.h"
#include "server/spec_hash.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/spec/resolved_case.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

// Every stored case's id and serialized spec, read before a migration
// rewrites the rows.
absl::StatusOr<std::vector<std::pair<int64_t, std::string>>> StoredSpecs(
    Database& db) {
  ASSIGN_OR_RETURN(auto select, db.Prepare("SELECT id, spec FROM cases"));
  std::vector<std::pair<int64_t, std::string>> rows;
  for (;;) {
    ASSIGN_OR_RETURN(auto row, select->Step());
    if (!row) break;
    rows.emplace_back(select->Int(0), select->Blob(1));
  }
  return rows;
}

// Rehashes every stored spec with the one canonical form of round 2
// (solver/spec/canonical_spec.h: defaults applied, so an explicit default
// and an omitted field hash alike). Without it a resubmission of a case
// stored before would not find it. A spec that no longer resolves keeps its
// hash: no new submission, which must resolve, can match it anyway.
absl::Status RehashSpecs(Database& db) {
  ASSIGN_OR_RETURN(auto rows, StoredSpecs(db));
  spec::ResolveOptions cheap;
  cheap.build_grid = false;
  for (const auto& [id, bytes] : rows) {
    v1::CaseSpec spec;
    if (!spec.ParseFromString(bytes)) continue;
    auto resolved = spec::ResolveCase(spec, cheap);
    if (!resolved.ok()) continue;
    ASSIGN_OR_RETURN(auto update,
                     db.Prepare("UPDATE cases SET spec_hash = ? WHERE id = ?"));
    (update)->Bind(1, CanonicalSpecHash(resolved->canonical_bytes)).Bind(2, id);
    RETURN_IF_ERROR(update->Run());
  }
  return absl::OkStatus();
}

// Writes what a stored case was run with into its spec where the spec
// leaves it out (`pin` returns whether it changed the spec), so that its
// results stay described by their spec and a new submission, which gets a
// newer default, is a new case. Then every hash is made again.
absl::Status PinOnStoredSpecs(Database& db,
                              const std::function<bool(v1::CaseSpec&)>& pin) {
  ASSIGN_OR_RETURN(auto rows, StoredSpecs(db));
  for (const auto& [id, bytes] : rows) {
    v1::CaseSpec spec;
    if (!spec.ParseFromString(bytes)) continue;
    if (!pin(spec)) continue;
    ASSIGN_OR_RETURN(auto update,
                     db.Prepare("UPDATE cases SET spec = ? WHERE id = ?"));
    const std::string pinned = spec.SerializeAsString();
    update->BindBlob(1, pinned.data(), pinned.size()).Bind(2, id);
    RETURN_IF_ERROR(update->Run());
  }
  return RehashSpecs(db);
}

// Cases stored before numerics.inner_solver existed were run by LU-SGS.
absl::Status PinLuSgsOnStoredSpecs(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    if (!spec.numerics().inner_solver().empty()) return false;
    spec.mutable_numerics()->set_inner_solver("lu_sgs");
    return true;
  });
}

// Cases stored before numerics.step_start and inner_load_tolerance existed
// started each step from Uⁿ and judged it by the residual alone.
absl::Status PinRoundOneDualTimeOnStoredSpecs(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    v1::NumericsSpec* n = spec.mutable_numerics();
    bool changed = false;
    if (n->step_start().empty()) {
      n->set_step_start("previous");
      changed = true;
    }
    if (!n->has_inner_load_tolerance()) {
      n->set_inner_load_tolerance(0.0);
      changed = true;
    }
    return changed;
  });
}

// Cases stored before newton_krylov (with its switch from line-implicit
// iterations) became the default inner solver ran the line-implicit one;
// newton_krylov cases that left the switch out ran it at 0.8.
absl::Status PinLineImplicitOnStoredSpecs(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    v1::NumericsSpec* n = spec.mutable_numerics();
    if (n->inner_solver().empty()) {
      n->set_inner_solver("line_implicit");
      return true;
    }
    if (n->inner_solver() == "newton_krylov" && !n->has_newton_switch()) {
      n->set_newton_switch(0.8);
      return true;
    }
    return false;
  });
}

// RANS cases stored before Newton–Krylov had defaults of its own for them
// ran it with the Euler ones (30 Krylov vectors, CFL to 1e7 and Newton
// from the first iteration now).
absl::Status PinEulerNewtonOnStoredRansSpecs(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    v1::NumericsSpec* n = spec.mutable_numerics();
    // Left out, the solver is newton_krylov (migration 6 pinned the
    // older ones).
    if (spec.flow().model() != v1::FlowSpec::RANS_SA ||
        !(n->inner_solver().empty() || n->inner_solver() == "newton_krylov")) {
      return false;
    }
    bool changed = false;
    if (!n->has_krylov_dimension()) {
      n->set_krylov_dimension(10);
      changed = true;
    }
    if (!n->has_cfl_max()) {
      n->set_cfl_max(1000);
      changed = true;
    }
    if (!n->has_newton_switch()) {
      n->set_newton_switch(0.9);
      changed = true;
    }
    return changed;
  });
}

// Viscous sections stored before their grids were smoothed by default ran
// on the algebraic grid; a spec that names its sweeps, 0 included, is left
// alone.
absl::Status PinUnsmoothedViscousSections(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    const v1::FlowSpec::Model model = spec.flow().model();
    if (!spec.geometry().has_section() || spec::LoadsGrid(spec.grid()) ||
        !(model == v1::FlowSpec::LAMINAR || model == v1::FlowSpec::RANS_SA) ||
        spec.grid().has_smoothing_iterations()) {
      return false;
    }
    spec.mutable_grid()->set_smoothing_iterations(0);
    return true;
  });
}

// Cases stored before the carbuncle fix became Roe's default ran Roe's
// flux everywhere: those whose scheme is Roe's, named or the viscous
// default, and that left the fix out. NND cases and stated fixes stay.
absl::Status PinRoeWithoutCarbuncleFix(Database& db) {
  return PinOnStoredSpecs(db, [](v1::CaseSpec& spec) {
    v1::NumericsSpec* n = spec.mutable_numerics();
    const v1::FlowSpec::Model model = spec.flow().model();
    const bool viscous =
        model == v1::FlowSpec::LAMINAR || model == v1::FlowSpec::RANS_SA;
    const bool roe = n->scheme() == "roe" || (n->scheme().empty() && viscous);
    if (!roe || n->has_carbuncle_fix()) return false;
    n->set_carbuncle_fix(false);
    return true;
  });
}

// The flow model of every stored case, from its spec (the column's
// default, EULER, is right for the Euler cases alone).
absl::Status IndexFlowModels(Database& db) {
  ASSIGN_OR_RETURN(auto rows, StoredSpecs(db));
  for (const auto& [id, bytes] : rows) {
    v1::CaseSpec spec;
    if (!spec.ParseFromString(bytes)) continue;
    ASSIGN_OR_RETURN(
        auto update,
        db.Prepare("UPDATE cases SET flow_model = ? WHERE id = ?"));
    update->Bind(1, int64_t{StoredFlowModel(spec.flow().model())}).Bind(2, id);
    RETURN_IF_ERROR(update->Run());
  }
  return absl::OkStatus();
}

// Spalart's compressibility correction of every stored case, from its
// spec (the column's default, 0, is right for the others).
absl::Status IndexSaCompressibility(Database& db) {
  ASSIGN_OR_RETURN(auto rows, StoredSpecs(db));
  for (const auto& [id, bytes] : rows) {
    v1::CaseSpec spec;
    if (!spec.ParseFromString(bytes)) continue;
    if (!spec.flow().sa_compressibility_correction()) continue;
    ASSIGN_OR_RETURN(
        auto update,
        db.Prepare("UPDATE cases SET sa_compressibility = 1 WHERE id = ?"));
    update->Bind(1, id);
    RETURN_IF_ERROR(update->Run());
  }
  return absl::OkStatus();
}

// Migration N takes user_version N-1 to N: its SQL, then its code. Append
// only: a released migration is never edited.
struct Migration {
  const char* sql;
  absl::Status (*code)(Database&);
};
const Migration kMigrations[] = {
    // 1: cases, tags, samples, residuals, derivatives, events.
    {R"sql(
CREATE TABLE cases (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  spec BLOB NOT NULL,               -- serialized dynderiv.v1.CaseSpec
  spec_hash TEXT NOT NULL,
  request_id TEXT UNIQUE,
  state INTEGER NOT NULL,
  priority INTEGER NOT NULL,
  owner TEXT NOT NULL,
  submit_time REAL NOT NULL,        -- Unix seconds
  start_time REAL,
  end_time REAL,
  error TEXT NOT NULL DEFAULT '',
  progress BLOB,                    -- serialized dynderiv.v1.Progress
  channels TEXT NOT NULL DEFAULT '',-- sample channel names, comma-separated
  result BLOB,                      -- GetDerivativesResponse without rows
  geometry_family INTEGER NOT NULL,
  motion TEXT NOT NULL,
  mach REAL NOT NULL,
  alpha_deg REAL NOT NULL,
  reduced_frequency REAL NOT NULL,
  amplitude_deg REAL NOT NULL,
  cg_x_fraction REAL NOT NULL,
  grid_cells INTEGER NOT NULL
);
CREATE INDEX cases_by_state ON cases (state, priority DESC, id);
CREATE INDEX cases_by_hash ON cases (spec_hash);
CREATE INDEX cases_by_condition ON cases (geometry_family, mach, cg_x_fraction);
CREATE TABLE case_tags (
  case_id INTEGER NOT NULL REFERENCES cases (id),
  tag TEXT NOT NULL,
  PRIMARY KEY (case_id, tag)
) WITHOUT ROWID;
CREATE INDEX case_tags_by_tag ON case_tags (tag, case_id);
CREATE TABLE geometry_parameters (
  case_id INTEGER NOT NULL REFERENCES cases (id),
  name TEXT NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (case_id, name)
) WITHOUT ROWID;
CREATE INDEX geometry_parameters_by_value ON geometry_parameters (name, value);
CREATE TABLE samples (
  case_id INTEGER NOT NULL REFERENCES cases (id),
  step INTEGER NOT NULL,
  t REAL NOT NULL,
  data BLOB NOT NULL,               -- doubles in the order of cases.channels
  PRIMARY KEY (case_id, step)
) WITHOUT ROWID;
CREATE TABLE residuals (
  case_id INTEGER NOT NULL REFERENCES cases (id),
  iteration INTEGER NOT NULL,
  residual REAL NOT NULL,
  PRIMARY KEY (case_id, iteration)
) WITHOUT ROWID;
CREATE TABLE derivatives (
  id INTEGER PRIMARY KEY,
  case_id INTEGER NOT NULL REFERENCES cases (id),
  name TEXT NOT NULL,
  method TEXT NOT NULL,
  value REAL NOT NULL,
  std_error REAL NOT NULL,
  is_rate INTEGER NOT NULL,
  reference_length REAL NOT NULL,
  reference_area REAL NOT NULL,
  moment_center_x REAL NOT NULL,
  moment_center_y REAL NOT NULL,
  moment_center_z REAL NOT NULL,
  spec_hash TEXT NOT NULL,
  solver_version TEXT NOT NULL,
  grid_cells INTEGER NOT NULL,
  cycles_used INTEGER NOT NULL,
  time REAL NOT NULL
);
CREATE INDEX derivatives_by_case ON derivatives (case_id);
CREATE INDEX derivatives_by_name ON derivatives (name, method, case_id);
CREATE TABLE events (
  case_id INTEGER NOT NULL REFERENCES cases (id),
  sequence INTEGER NOT NULL,
  event BLOB NOT NULL,              -- serialized dynderiv.v1.CaseEvent
  PRIMARY KEY (case_id, sequence)
) WITHOUT ROWID;
)sql",
     nullptr},
    // 2: spec hashes of the canonical form (issue 13).
    {nullptr, &RehashSpecs},
    // 3: numerics.inner_solver (issue 14): stored cases ran LU-SGS.
    {nullptr, &PinLuSgsOnStoredSpecs},
    // 4: the result quality of each derivative (issue 14); 0 = not
    // recorded, as for every result stored before.
    {R"sql(
ALTER TABLE derivatives ADD COLUMN quality INTEGER NOT NULL DEFAULT 0;
ALTER TABLE derivatives ADD COLUMN solves INTEGER NOT NULL DEFAULT 0;
ALTER TABLE derivatives ADD COLUMN unconverged_solves INTEGER NOT NULL
  DEFAULT 0;
)sql",
     nullptr},
    // 5: numerics.step_start and inner_load_tolerance (issue 14): stored
    // cases started from Uⁿ, judged by the residual.
    {nullptr, &PinRoundOneDualTimeOnStoredSpecs},
    // 6: newton_krylov became the default inner solver, its switch 0.9
    // (issue 14): stored cases that left them out ran line_implicit, or
    // newton_krylov at 0.8.
    {nullptr, &PinLineImplicitOnStoredSpecs},
    // 7: flow.model as a column to search by (issue 15), taken from each
    // stored spec.
    {R"sql(
ALTER TABLE cases ADD COLUMN flow_model INTEGER NOT NULL DEFAULT 1;
)sql",
     &IndexFlowModels},
    // 8: Newton–Krylov's RANS defaults (issue 15): stored RANS cases ran
    // the Euler ones.
    {nullptr, &PinEulerNewtonOnStoredRansSpecs},
    // 9: the cluster job of each case the Slurm executor runs (issue 19),
    // so a restarted daemon follows the jobs instead of starting them
    // again. A worker token is kept as its SHA-256 digest only.
    {R"sql(
CREATE TABLE cluster_jobs (
  case_id INTEGER PRIMARY KEY REFERENCES cases (id) ON DELETE CASCADE,
  job_id TEXT NOT NULL,
  attempt INTEGER NOT NULL,
  token_digest BLOB NOT NULL,
  report_sequence INTEGER NOT NULL DEFAULT 0,
  interrupted_at_step INTEGER NOT NULL DEFAULT -1
);
)sql",
     nullptr},
    // 10: uploaded grids (issue 16): each file once by its SHA-256, with
    // its owners and the name each gave it.
    {R"sql(
CREATE TABLE grids (
  sha256 TEXT PRIMARY KEY,
  format INTEGER NOT NULL,          -- dynderiv.v1.GridFormat
  size_bytes INTEGER NOT NULL,
  blocks INTEGER NOT NULL,
  cells INTEGER NOT NULL,
  upload_time REAL NOT NULL
) WITHOUT ROWID;
CREATE TABLE grid_owners (
  sha256 TEXT NOT NULL REFERENCES grids (sha256) ON DELETE CASCADE,
  owner TEXT NOT NULL,
  name TEXT NOT NULL,
  upload_time REAL NOT NULL,
  PRIMARY KEY (sha256, owner)
) WITHOUT ROWID;
CREATE INDEX grid_owners_by_owner ON grid_owners (owner, upload_time);
)sql",
     nullptr},
    // 11: numerics.time_method (issue 18) as a column to search by; every
    // stored case was marched in time, and the method's default now enters
    // the canonical form, so every hash is made again.
    {R"sql(
ALTER TABLE cases ADD COLUMN time_method INTEGER NOT NULL DEFAULT 1;
)sql",
     &RehashSpecs},
    // 12: a finned body's left-out tip chord is its root chord in the
    // canonical form (issue 17), so the finned cases' hashes are made again.
    {nullptr, &RehashSpecs},
    // 13: viscous sections' grids smoothed by default (issue 15): stored
    // ones that left the sweeps out ran unsmoothed.
    {nullptr, &PinUnsmoothedViscousSections},
    // 14: numerics.harmonic_oversampling (issue 18): its default, 1 (what
    // every stored harmonic balance ran), enters the canonical form of
    // harmonic-balance cases, so every hash is made again.
    {nullptr, &RehashSpecs},
    // 15: Spalart's compressibility correction (issue 17) as a column to
    // search by, so that SA and SA-comp results are told apart.
    {R"sql(
ALTER TABLE cases ADD COLUMN sa_compressibility INTEGER NOT NULL DEFAULT 0;
)sql",
     &IndexSaCompressibility},
    // 16: numerics.carbuncle_fix true by default with Roe's flux (issue
    // 14): stored Roe cases that left it out ran without it.
    {nullptr, &PinRoeWithoutCarbuncleFix},
};

constexpr int kMigrationCount = sizeof(kMigrations) / sizeof(kMigrations[0]);
static_assert(kMigrationCount == kSchemaVersion);

}  // namespace

absl::StatusOr<int> SchemaVersion(Database& db) {
  ASSIGN_OR_RETURN(auto stmt, db.Prepare("PRAGMA user_version"));
  RETURN_IF_ERROR(stmt->Step().status());
  const int version = static_cast<int>(stmt->Int(0));
  db.ResetStatements();
  return version;
}

absl::Status MigrateSchema(Database& db, int target) {
  ASSIGN_OR_RETURN(auto version, SchemaVersion(db));
  if (version > kSchemaVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the database has schema version ", version, "; this dynderivd ",
        "understands up to ", kSchemaVersion, " (upgrade dynderivd)"));
  }
  for (int v = version; v < target; ++v) {
    absl::Status s = db.WriteTransaction([&] {
      if (kMigrations[v].sql != nullptr) {
        RETURN_IF_ERROR(db.Exec(kMigrations[v].sql));
      }
      if (kMigrations[v].code != nullptr) {
        RETURN_IF_ERROR(kMigrations[v].code(db));
      }
      // PRAGMA takes no bound parameters; the value is our own constant.
      return db.Exec(absl::StrCat("PRAGMA user_version = ", v + 1).c_str());
    });
    if (!s.ok()) {
      return absl::Status(s.code(), absl::StrCat("schema migration to version ",
                                                 v + 1, ": ", s.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::server
