#include "server/case_store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "server/case_id.h"
#include "server/connection_pool.h"
#include "server/derivative_store.h"
#include "server/history_store.h"
#include "server/schema.h"
#include "server/spec_hash.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"
#include "tests/server/server_test_support.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

class CaseStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::FreshDatabasePath("dynderiv_store_");
    auto pool = ConnectionPool::Open(path_.string());
    ASSERT_TRUE(pool.ok()) << pool.status();
    pool_ = *std::move(pool);
    cases_ = std::make_unique<CaseStore>(*pool_);
    history_ = std::make_unique<HistoryStore>(*pool_);
    derivatives_ = std::make_unique<DerivativeStore>(*pool_);
  }

  NewCase Case(const std::string& hash, double mach = 2.0) {
    NewCase c;
    c.spec.set_name("case " + hash);
    c.spec.add_tags("sweep");
    c.spec.mutable_flow()->set_mach(mach);
    c.spec_hash = hash;
    c.owner = "alice";
    c.index.family = v1::OGIVE_CYLINDER;
    c.index.motion = "pitch";
    c.index.mach = mach;
    c.index.cg_x_fraction = 0.6;
    c.index.geometry_parameters["ogive_cylinder.total_length_calibers"] = 5;
    return c;
  }

  int64_t Id(const SubmitOutcome& o) { return std::stoll(o.c.id().substr(2)); }

  std::filesystem::path path_;
  std::unique_ptr<ConnectionPool> pool_;
  std::unique_ptr<CaseStore> cases_;
  std::unique_ptr<HistoryStore> history_;
  std::unique_ptr<DerivativeStore> derivatives_;
};

TEST_F(CaseStoreTest, MigratesOnceAndRefusesANewerSchema) {
  auto db = Database::Open(path_.string());
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(*SchemaVersion(**db), kSchemaVersion);
  // Reopening keeps the data (no migration runs twice).
  ASSERT_TRUE(cases_->Insert(Case("h1")).ok());
  pool_.reset();
  auto again = ConnectionPool::Open(path_.string());
  ASSERT_TRUE(again.ok()) << again.status();
  CaseStore reopened(**again);
  EXPECT_TRUE(reopened.Get(1).ok());
  ASSERT_TRUE((*db)->Exec("PRAGMA user_version = 99").ok());
  auto newer = ConnectionPool::Open(path_.string());
  EXPECT_EQ(newer.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(newer.status().message(), HasSubstr("schema version 99"));
}

// A store written by round 1 hashed the spec as submitted; migration 2
// rehashes it in the canonical form, so the same case submitted now (its
// defaults applied) finds the stored one.
// Inserts a succeeded case row with `bytes` as its spec, as an older
// daemon stored it (hash "old").
void InsertStoredCase(Database& db, const std::string& bytes) {
  auto insert = db.Prepare(
      "INSERT INTO cases (name, spec, spec_hash, state, priority, owner, "
      "submit_time, geometry_family, motion, mach, alpha_deg, "
      "reduced_frequency, amplitude_deg, cg_x_fraction, grid_cells) VALUES "
      "('stored', ?, 'old', ?, 0, 'x', 0, 0, 'pitch', 2.5, 0, 0.1, 1, 0.6, "
      "20480)");
  ASSERT_TRUE(insert.ok()) << insert.status();
  (*insert)
      ->BindBlob(1, bytes.data(), bytes.size())
      .Bind(2, int64_t{v1::SUCCEEDED});
  ASSERT_TRUE((*insert)->Run().ok());
}

// Every stored case's spec and hash, in the order they were stored.
void StoredSpecsAndHashes(Database& db, std::vector<v1::CaseSpec>& specs,
                          std::vector<std::string>& hashes) {
  auto select = db.Prepare("SELECT spec, spec_hash FROM cases ORDER BY id");
  ASSERT_TRUE(select.ok());
  for (;;) {
    auto row = (*select)->Step();
    ASSERT_TRUE(row.ok());
    if (!*row) break;
    specs.emplace_back();
    ASSERT_TRUE(specs.back().ParseFromString((*select)->Blob(0)));
    hashes.push_back((*select)->Text(1));
  }
}

// The spec hash a submission of `s` looks its case up by.
std::string HashOf(const v1::CaseSpec& s) {
  spec::ResolveOptions cheap;
  cheap.build_grid = false;
  auto resolved = spec::ResolveCase(s, cheap);
  EXPECT_TRUE(resolved.ok()) << resolved.status();
  return resolved.ok() ? CanonicalSpecHash(resolved->canonical_bytes) : "";
}

// What a case stored in round 1 ran with, as the migrations write it.
v1::CaseSpec RunByRoundOne(v1::CaseSpec spec) {
  v1::NumericsSpec* n = spec.mutable_numerics();
  n->set_inner_solver("lu_sgs");
  n->set_step_start("previous");
  n->set_inner_load_tolerance(0.0);
  return spec;
}

TEST(SchemaMigrationTest, VersionTwoRehashesStoredSpecs) {
  const auto path = test::FreshDatabasePath("dynderiv_rehash_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 1).ok());
  const v1::CaseSpec spec = test::DemoSpec();
  const std::string good = spec.SerializeAsString();
  const std::string bad = "not a spec";
  for (const std::string* bytes : {&good, &bad}) {
    InsertStoredCase(**db, *bytes);
  }
  ASSERT_TRUE(MigrateSchema(**db, 2).ok());
  EXPECT_EQ(*SchemaVersion(**db), 2);
  db->reset();

  // Opening the store completes the migrations: the later ones write what
  // the stored case ran with into its spec.
  const std::string now = HashOf(RunByRoundOne(spec));
  ASSERT_FALSE(now.empty());
  auto pool = ConnectionPool::Open(path.string());
  ASSERT_TRUE(pool.ok()) << pool.status();
  CaseStore cases(**pool);
  auto found = cases.FindExisting("", now, false);
  ASSERT_TRUE(found.ok()) << found.status();
  ASSERT_TRUE(found->has_value());
  EXPECT_EQ((*found)->id(), "c-000001");
  EXPECT_EQ((*found)->spec_hash(), now);
  // The row whose spec does not parse keeps its hash.
  auto raw = Database::Open(path.string());
  ASSERT_TRUE(raw.ok());
  auto hash = (*raw)->Prepare("SELECT spec_hash FROM cases WHERE id = 2");
  ASSERT_TRUE(hash.ok());
  ASSERT_TRUE(*(*hash)->Step());
  EXPECT_EQ((*hash)->Text(0), "old");
}

// Cases stored before numerics.inner_solver were run by LU-SGS: migration
// 3 writes that into their specs, so the same spec submitted now (the
// line-implicit solver by default) is a new case, and one that asks for
// lu_sgs finds the stored one.
TEST(SchemaMigrationTest, VersionThreePinsLuSgsOnStoredSpecs) {
  // (Migration 5 pins the round-1 step start too: RunByRoundOne.)
  const auto path = test::FreshDatabasePath("dynderiv_pin_lusgs_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 2).ok());
  const v1::CaseSpec spec = test::DemoSpec();
  ASSERT_TRUE(spec.numerics().inner_solver().empty());
  InsertStoredCase(**db, spec.SerializeAsString());
  ASSERT_TRUE(MigrateSchema(**db).ok());
  EXPECT_EQ(*SchemaVersion(**db), kSchemaVersion);
  db->reset();

  const v1::CaseSpec lusgs = RunByRoundOne(spec);
  auto pool = ConnectionPool::Open(path.string());
  ASSERT_TRUE(pool.ok()) << pool.status();
  CaseStore cases(**pool);
  auto found = cases.FindExisting("", HashOf(lusgs), false);
  ASSERT_TRUE(found.ok()) << found.status();
  ASSERT_TRUE(found->has_value());
  EXPECT_EQ((*found)->spec().numerics().inner_solver(), "lu_sgs");
  auto fresh = cases.FindExisting("", HashOf(spec), false);
  ASSERT_TRUE(fresh.ok()) << fresh.status();
  EXPECT_FALSE(fresh->has_value());
  // Only LU-SGS pinned is not what the case ran with either.
  v1::CaseSpec only_lusgs = spec;
  only_lusgs.mutable_numerics()->set_inner_solver("lu_sgs");
  auto partial = cases.FindExisting("", HashOf(only_lusgs), false);
  ASSERT_TRUE(partial.ok()) << partial.status();
  EXPECT_FALSE(partial->has_value());
}

// The numerics of every stored spec, in id order.
std::vector<v1::NumericsSpec> StoredNumerics(Database& db) {
  std::vector<v1::NumericsSpec> numerics;
  auto select = db.Prepare("SELECT spec FROM cases ORDER BY id");
  EXPECT_TRUE(select.ok());
  if (!select.ok()) return numerics;
  for (;;) {
    auto row = (*select)->Step();
    EXPECT_TRUE(row.ok());
    if (!row.ok() || !*row) break;
    v1::CaseSpec s;
    EXPECT_TRUE(s.ParseFromString((*select)->Blob(0)));
    numerics.push_back(s.numerics());
  }
  return numerics;
}

// Migration 5: stored cases started each step from Uⁿ and judged it by the
// residual alone; what a spec states already is kept.
TEST(SchemaMigrationTest, VersionFivePinsTheRoundOneStepStart) {
  const auto path = test::FreshDatabasePath("dynderiv_pin_step_start_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 4).ok());
  v1::CaseSpec stated = test::DemoSpec();
  stated.mutable_numerics()->set_inner_load_tolerance(0.01);
  for (const v1::CaseSpec& s : {test::DemoSpec(), stated}) {
    InsertStoredCase(**db, s.SerializeAsString());
  }
  ASSERT_TRUE(MigrateSchema(**db).ok());
  const std::vector<v1::NumericsSpec> numerics = StoredNumerics(**db);
  ASSERT_EQ(numerics.size(), 2u);
  for (const v1::NumericsSpec& n : numerics) {
    EXPECT_EQ(n.step_start(), "previous");
    EXPECT_TRUE(n.has_inner_load_tolerance());
  }
  EXPECT_EQ(numerics[0].inner_load_tolerance(), 0.0);
  EXPECT_EQ(numerics[1].inner_load_tolerance(), 0.01);
}

// Migration 6: cases stored while line_implicit was the default, leaving
// inner_solver out, ran it; the same spec submitted now (newton_krylov with
// its switch) is a new case, and one naming line_implicit finds the stored
// one. A solver a spec names is kept, and newton_krylov's switch pinned at
// the 0.8 it ran with.
TEST(SchemaMigrationTest, VersionSixPinsLineImplicitOnStoredSpecs) {
  const auto path = test::FreshDatabasePath("dynderiv_pin_line_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 5).ok());
  const v1::CaseSpec spec = test::DemoSpec();
  ASSERT_TRUE(spec.numerics().inner_solver().empty());
  v1::CaseSpec named = spec;
  named.mutable_numerics()->set_inner_solver("lu_sgs");
  v1::CaseSpec newton = spec;
  newton.mutable_numerics()->set_inner_solver("newton_krylov");
  for (const v1::CaseSpec& s : {spec, named, newton}) {
    InsertStoredCase(**db, s.SerializeAsString());
  }
  ASSERT_TRUE(MigrateSchema(**db).ok());
  EXPECT_EQ(*SchemaVersion(**db), kSchemaVersion);
  db->reset();

  v1::CaseSpec line = spec;
  line.mutable_numerics()->set_inner_solver("line_implicit");
  auto pool = ConnectionPool::Open(path.string());
  ASSERT_TRUE(pool.ok()) << pool.status();
  CaseStore cases(**pool);
  auto found = cases.FindExisting("", HashOf(line), false);
  ASSERT_TRUE(found.ok()) << found.status();
  ASSERT_TRUE(found->has_value());
  EXPECT_EQ((*found)->id(), "c-000001");
  EXPECT_EQ((*found)->spec().numerics().inner_solver(), "line_implicit");
  auto fresh = cases.FindExisting("", HashOf(spec), false);
  ASSERT_TRUE(fresh.ok()) << fresh.status();
  EXPECT_FALSE(fresh->has_value());
  auto kept = cases.FindExisting("", HashOf(named), false);
  ASSERT_TRUE(kept.ok()) << kept.status();
  ASSERT_TRUE(kept->has_value());
  EXPECT_EQ((*kept)->id(), "c-000002");
  // A newton_krylov case ran the switch of its day, 0.8.
  v1::CaseSpec switch_then = newton;
  switch_then.mutable_numerics()->set_newton_switch(0.8);
  auto pinned = cases.FindExisting("", HashOf(switch_then), false);
  ASSERT_TRUE(pinned.ok()) << pinned.status();
  ASSERT_TRUE(pinned->has_value());
  EXPECT_EQ((*pinned)->id(), "c-000003");
  auto now = cases.FindExisting("", HashOf(newton), false);
  ASSERT_TRUE(now.ok()) << now.status();
  EXPECT_FALSE(now->has_value());
}

// Migration 7: the flow model becomes a column to search by, taken from
// each stored spec (an omitted model is the Euler it means).
TEST(SchemaMigrationTest, VersionSevenIndexesTheFlowModel) {
  const auto path = test::FreshDatabasePath("dynderiv_flow_model_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 6).ok());
  std::vector<v1::FlowSpec::Model> models = {
      v1::FlowSpec::MODEL_UNSPECIFIED, v1::FlowSpec::LAMINAR,
      v1::FlowSpec::RANS_SA, v1::FlowSpec::EULER};
  for (v1::FlowSpec::Model model : models) {
    v1::CaseSpec spec = test::DemoSpec();
    spec.mutable_flow()->set_model(model);
    InsertStoredCase(**db, spec.SerializeAsString());
  }
  ASSERT_TRUE(MigrateSchema(**db).ok());
  auto select = (*db)->Prepare("SELECT flow_model FROM cases ORDER BY id");
  ASSERT_TRUE(select.ok());
  std::vector<int64_t> stored;
  for (;;) {
    auto row = (*select)->Step();
    ASSERT_TRUE(row.ok());
    if (!*row) break;
    stored.push_back((*select)->Int(0));
  }
  EXPECT_EQ(stored,
            (std::vector<int64_t>{v1::FlowSpec::EULER, v1::FlowSpec::LAMINAR,
                                  v1::FlowSpec::RANS_SA, v1::FlowSpec::EULER}));
}

// Migration 11: every stored case was marched in time; the time method's
// default enters the canonical form, so a resubmission of a stored case
// still finds it once the hashes are made again.
TEST(SchemaMigrationTest, VersionElevenIndexesTheTimeMethodAndRehashes) {
  const auto path = test::FreshDatabasePath("dynderiv_time_method_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 10).ok());
  const v1::CaseSpec spec = test::DemoSpec();
  InsertStoredCase(**db, spec.SerializeAsString());
  ASSERT_TRUE(MigrateSchema(**db).ok());
  auto select =
      (*db)->Prepare("SELECT time_method, spec_hash FROM cases ORDER BY id");
  ASSERT_TRUE(select.ok());
  auto row = (*select)->Step();
  ASSERT_TRUE(row.ok() && *row);
  EXPECT_EQ((*select)->Int(0), int64_t{v1::DUAL_TIME});
  EXPECT_EQ((*select)->Text(1), HashOf(spec));
  v1::CaseSpec balance = spec;
  balance.mutable_numerics()->clear_steps_per_cycle();
  balance.mutable_numerics()->set_time_method("harmonic_balance");
  EXPECT_NE(HashOf(balance), HashOf(spec));
}

// Migration 12: a finned body's left-out tip chord became its root chord
// in the canonical form; a case stored before is found by a submission
// that states the root chord as its tip chord.
TEST(SchemaMigrationTest, VersionTwelveRehashesFinnedSpecs) {
  const auto path = test::FreshDatabasePath("dynderiv_tip_chord_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 11).ok());
  v1::CaseSpec finner = test::DemoSpec();
  const v1::OgiveCylinder ogive = finner.geometry().ogive_cylinder();
  finner.mutable_geometry()->clear_ogive_cylinder();
  v1::FinnedBody& body = *finner.mutable_geometry()->mutable_finned_body();
  *body.mutable_ogive_cylinder() = ogive;
  body.mutable_fins()->set_count(4);
  body.mutable_fins()->set_root_chord(0.5);
  body.mutable_fins()->set_span(0.5);
  InsertStoredCase(**db, finner.SerializeAsString());
  ASSERT_TRUE(MigrateSchema(**db).ok());
  auto select = (*db)->Prepare("SELECT spec_hash FROM cases");
  ASSERT_TRUE(select.ok());
  auto row = (*select)->Step();
  ASSERT_TRUE(row.ok() && *row);
  v1::CaseSpec stated = finner;
  stated.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_tip_chord(0.5);
  EXPECT_EQ((*select)->Text(0), HashOf(stated));
  EXPECT_EQ(HashOf(stated), HashOf(finner));
}

// Migration 14: harmonic_oversampling's default enters the canonical form
// of harmonic-balance cases; a stored one is found again by its
// resubmission, with the default stated or left out.
TEST(SchemaMigrationTest, VersionFourteenRehashesHarmonicBalanceSpecs) {
  const auto path = test::FreshDatabasePath("dynderiv_oversampling_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 13).ok());
  v1::CaseSpec hb = test::DemoSpec();
  hb.mutable_numerics()->clear_steps_per_cycle();
  hb.mutable_numerics()->set_time_method("harmonic_balance");
  InsertStoredCase(**db, hb.SerializeAsString());
  ASSERT_TRUE(MigrateSchema(**db).ok());
  auto select = (*db)->Prepare("SELECT spec_hash FROM cases");
  ASSERT_TRUE(select.ok());
  auto row = (*select)->Step();
  ASSERT_TRUE(row.ok() && *row);
  v1::CaseSpec stated = hb;
  stated.mutable_numerics()->set_harmonic_oversampling(1.0);
  EXPECT_EQ((*select)->Text(0), HashOf(stated));
  EXPECT_EQ(HashOf(stated), HashOf(hb));
  v1::CaseSpec dealiased = hb;
  dealiased.mutable_numerics()->set_harmonic_oversampling(2.0);
  EXPECT_NE(HashOf(dealiased), HashOf(hb));
}

// Migration 15: the correction of each stored case, from its spec.
TEST(SchemaMigrationTest, VersionFifteenIndexesTheCompressibilityCorrection) {
  const auto path = test::FreshDatabasePath("dynderiv_sa_comp_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 14).ok());
  v1::CaseSpec comp = test::DemoSpec();
  comp.mutable_flow()->set_model(v1::FlowSpec::RANS_SA);
  comp.mutable_flow()->set_sa_compressibility_correction(true);
  InsertStoredCase(**db, comp.SerializeAsString());
  InsertStoredCase(**db, test::DemoSpec().SerializeAsString());
  ASSERT_TRUE(MigrateSchema(**db).ok());
  auto select =
      (*db)->Prepare("SELECT sa_compressibility FROM cases ORDER BY id");
  ASSERT_TRUE(select.ok());
  auto row = (*select)->Step();
  ASSERT_TRUE(row.ok() && *row);
  EXPECT_EQ((*select)->Int(0), 1);
  row = (*select)->Step();
  ASSERT_TRUE(row.ok() && *row);
  EXPECT_EQ((*select)->Int(0), 0);
}

// Migration 13: viscous sections that left the smoothing out ran on the
// algebraic grid, which their specs now say, so a new submission (smoothed
// by default) is a new case; Euler sections and stated sweeps stay.
TEST(SchemaMigrationTest, VersionThirteenPinsUnsmoothedViscousSections) {
  const auto path = test::FreshDatabasePath("dynderiv_pin_smoothing_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 12).ok());
  auto section = spec::ParseCaseJson(
      R"({"geometry": {"section": {"shape": "DIAMOND", "thickness_ratio":
          0.03, "chord": 1}}, "motion": {"steady": {}},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 2e4}})",
      "section");
  ASSERT_TRUE(section.ok()) << section.status();
  v1::CaseSpec stated = *section;
  stated.mutable_grid()->set_smoothing_iterations(20);
  v1::CaseSpec euler = *section;
  euler.mutable_flow()->set_model(v1::FlowSpec::EULER);
  euler.mutable_flow()->clear_reynolds();
  for (const v1::CaseSpec& s : {*section, stated, euler}) {
    InsertStoredCase(**db, s.SerializeAsString());
  }
  // Not beyond 13: migration 16 pins the carbuncle fix on viscous cases.
  ASSERT_TRUE(MigrateSchema(**db, 13).ok());
  std::vector<v1::CaseSpec> specs;
  std::vector<std::string> hashes;
  StoredSpecsAndHashes(**db, specs, hashes);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_TRUE(specs[0].grid().has_smoothing_iterations());
  EXPECT_EQ(specs[0].grid().smoothing_iterations(), 0u);
  EXPECT_NE(hashes[0], HashOf(*section));  // resubmitted: smoothed, new
  EXPECT_EQ(specs[1].grid().smoothing_iterations(), 20u);
  EXPECT_EQ(hashes[1], HashOf(stated));
  EXPECT_FALSE(specs[2].grid().has_smoothing_iterations());
  EXPECT_EQ(hashes[2], HashOf(euler));
}

// Migration 16: Roe cases that left the carbuncle fix out ran without it,
// which their specs now say, so a new submission (with the fix by default)
// is a new case; NND cases and a stated fix stay.
TEST(SchemaMigrationTest, VersionSixteenPinsRoeWithoutTheCarbuncleFix) {
  const auto path = test::FreshDatabasePath("dynderiv_pin_carbuncle_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 15).ok());
  v1::CaseSpec viscous = test::DemoSpec();  // the scheme left out
  viscous.mutable_flow()->set_model(v1::FlowSpec::RANS_SA);
  viscous.mutable_flow()->set_reynolds(1e6);
  viscous.mutable_grid()->set_wall_spacing(1e-5);  // y⁺ below 1
  v1::CaseSpec named = test::DemoSpec();           // Euler, Roe named
  named.mutable_numerics()->set_scheme("roe");
  v1::CaseSpec stated = named;
  stated.mutable_numerics()->set_carbuncle_fix(true);
  const v1::CaseSpec euler = test::DemoSpec();  // NND, the Euler default
  for (const v1::CaseSpec& s : {viscous, named, stated, euler}) {
    InsertStoredCase(**db, s.SerializeAsString());
  }
  ASSERT_TRUE(MigrateSchema(**db).ok());
  std::vector<v1::CaseSpec> specs;
  std::vector<std::string> hashes;
  StoredSpecsAndHashes(**db, specs, hashes);
  ASSERT_EQ(specs.size(), 4u);
  for (int i : {0, 1}) {
    EXPECT_TRUE(specs[i].numerics().has_carbuncle_fix()) << i;
    EXPECT_FALSE(specs[i].numerics().carbuncle_fix()) << i;
  }
  EXPECT_NE(hashes[0], HashOf(viscous));  // resubmitted: with the fix, new
  EXPECT_NE(hashes[1], HashOf(named));
  EXPECT_TRUE(specs[2].numerics().carbuncle_fix());
  EXPECT_EQ(hashes[2], HashOf(stated));
  EXPECT_EQ(hashes[2], HashOf(named));  // the fix stated is the default
  EXPECT_FALSE(specs[3].numerics().has_carbuncle_fix());
  EXPECT_EQ(hashes[3], HashOf(euler));
}

// Migration 8: RANS cases that left Newton–Krylov's settings out ran the
// Euler defaults, which their specs now say; other cases and settings a
// spec names are left alone.
TEST(SchemaMigrationTest, VersionEightPinsEulerNewtonOnRansSpecs) {
  const auto path = test::FreshDatabasePath("dynderiv_pin_rans_");
  auto db = Database::Open(path.string());
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE(MigrateSchema(**db, 7).ok());
  v1::CaseSpec rans = test::DemoSpec();
  rans.mutable_flow()->set_model(v1::FlowSpec::RANS_SA);
  rans.mutable_flow()->set_reynolds(1e6);
  v1::CaseSpec named = rans;
  named.mutable_numerics()->set_krylov_dimension(40);
  for (const v1::CaseSpec& s : {rans, named, test::DemoSpec()}) {
    InsertStoredCase(**db, s.SerializeAsString());
  }
  ASSERT_TRUE(MigrateSchema(**db).ok());
  const std::vector<v1::NumericsSpec> numerics = StoredNumerics(**db);
  ASSERT_EQ(numerics.size(), 3u);
  EXPECT_EQ(numerics[0].krylov_dimension(), 10u);
  EXPECT_EQ(numerics[0].cfl_max(), 1000.0);
  EXPECT_EQ(numerics[0].newton_switch(), 0.9);
  EXPECT_EQ(numerics[1].krylov_dimension(), 40u);
  EXPECT_EQ(numerics[1].cfl_max(), 1000.0);
  EXPECT_FALSE(numerics[2].has_krylov_dimension());
}

TEST_F(CaseStoreTest, RequestIdAndSpecHashReturnTheExistingCase) {
  NewCase a = Case("same");
  a.request_id = "r1";
  auto first = cases_->Insert(a);
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_FALSE(first->existing);
  EXPECT_EQ(first->c.state(), v1::QUEUED);
  EXPECT_THAT(first->c.tags(), ::testing::ElementsAre("sweep"));
  // The same request id, even with another spec: the first response.
  NewCase other = Case("different");
  other.request_id = "r1";
  auto repeat = cases_->Insert(other);
  EXPECT_TRUE(repeat->existing);
  EXPECT_EQ(repeat->c.id(), first->c.id());
  // The same spec hash under another request id.
  NewCase same = Case("same");
  same.request_id = "r2";
  EXPECT_EQ(cases_->Insert(same)->c.id(), first->c.id());
  same.force = true;
  auto forced = cases_->Insert(same);
  EXPECT_FALSE(forced->existing);
  EXPECT_NE(forced->c.id(), first->c.id());
  // A failed case is not returned for its spec: it may be retried.
  ASSERT_TRUE(cases_->Transition(Id(*first), v1::FAILED, "boom").ok());
  ASSERT_TRUE(cases_->Transition(Id(*forced), v1::FAILED, "boom").ok());
  EXPECT_FALSE(cases_->Insert(Case("same"))->existing);
  // Without room only existing cases come back.
  NewCase full = Case("new one");
  full.may_insert = false;
  auto refused = cases_->Insert(full);
  EXPECT_FALSE(refused->existing);
  EXPECT_TRUE(refused->c.id().empty());
  EXPECT_EQ(cases_->List({}, 100)->cases_size(), 3);
}

TEST_F(CaseStoreTest, TransitionsAreLoggedWithIncreasingSequences) {
  const int64_t id = Id(*cases_->Insert(Case("t")));
  auto running = cases_->StartIfQueued(id);
  ASSERT_TRUE(running.ok() && running->has_value());
  EXPECT_EQ((*running)->sequence(), 2u);
  EXPECT_FALSE(cases_->StartIfQueued(id)->has_value());
  v1::CaseEvent progress;
  progress.mutable_progress()->set_step(7);
  EXPECT_EQ(cases_->Append(id, progress)->sequence(), 3u);
  EXPECT_EQ(cases_->Get(id)->progress().step(), 7u);
  // Queued again (a drain), then cancelled while queued.
  ASSERT_TRUE(cases_->Transition(id, v1::QUEUED).ok());
  EXPECT_FALSE(cases_->Get(id)->has_start_time());
  auto cancelled = cases_->CancelIfQueued(id);
  ASSERT_TRUE(cancelled.ok() && cancelled->has_value());
  EXPECT_EQ(cases_->Get(id)->state(), v1::CANCELLED);
  auto again = cases_->CancelIfQueued(id);
  EXPECT_EQ(again.status().code(), absl::StatusCode::kFailedPrecondition);
  auto events = cases_->EventsAfter(id, 0, 100);
  ASSERT_EQ(events->size(), 5u);
  for (size_t n = 0; n < events->size(); ++n) {
    EXPECT_EQ((*events)[n].sequence(), n + 1);
  }
  EXPECT_EQ(cases_->EventsAfter(id, 3, 100)->size(), 2u);
  EXPECT_EQ(*cases_->LastSequence(id), 5u);
  EXPECT_EQ(cases_->Get(999).status().code(), absl::StatusCode::kNotFound);
}

TEST_F(CaseStoreTest, SamplesAreContiguousAndNeverDuplicated) {
  const int64_t id = Id(*cases_->Insert(Case("s")));
  std::vector<run::StepSample> samples;
  for (int n = 0; n < 10; ++n) {
    run::StepSample s;
    s.step = n;
    s.t = 0.5 * n;
    s.channels = {{"Cm", -0.1 * n}, {"alpha_deg", 1.0 * n}};
    samples.push_back(s);
  }
  ASSERT_TRUE(history_->Append(id, samples).ok());
  // A step stored twice fails the whole batch, loudly.
  auto dup = history_->Append(id, {samples[3]});
  EXPECT_EQ(dup.code(), absl::StatusCode::kAlreadyExists);
  EXPECT_THAT(dup.message(), HasSubstr("step 3"));
  EXPECT_EQ(*history_->Extent(id), std::make_pair(int64_t{10}, int64_t{9}));
  auto slice = history_->Read(id, {"t", "Cm"}, 1, 3, 100);
  ASSERT_TRUE(slice.ok()) << slice.status();
  EXPECT_THAT(slice->steps, ::testing::ElementsAre(1, 4, 7));
  EXPECT_THAT(slice->columns[0], ::testing::ElementsAre(0.5, 2.0, 3.5));
  EXPECT_DOUBLE_EQ(slice->columns[1][2], -0.7);
  EXPECT_EQ(slice->next_step, -1);
  auto paged = history_->Read(id, {}, 0, 1, 4);
  EXPECT_EQ(paged->channels,
            (std::vector<std::string>{"t", "Cm", "alpha_deg"}));
  EXPECT_EQ(paged->next_step, 4);
  auto unknown = history_->Read(id, {"CX"}, 0, 1, 4);
  EXPECT_EQ(unknown.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(unknown.status().message(), HasSubstr("known: t, Cm, alpha_deg"));
  ASSERT_TRUE(history_->Truncate(id, 5).ok());
  EXPECT_EQ(*history_->Extent(id), std::make_pair(int64_t{6}, int64_t{5}));
  EXPECT_TRUE(history_->Append(id, {samples[6]}).ok());
}

TEST_F(CaseStoreTest, DerivativesStorePerLOverVAndQueryByCondition) {
  std::vector<int64_t> ids;
  for (double mach : {1.5, 2.5, 3.5}) {
    const int64_t id = Id(*cases_->Insert(Case(std::to_string(mach), mach)));
    v1::GetDerivativesResponse r;
    r.set_cycles_used(3);
    r.add_warnings("w");
    auto* damping = r.add_derivatives();
    damping->set_name("Cm_q_plus_alphadot");
    damping->set_method("integral");
    damping->set_value(-2.0 * mach);  // as if per q·L/2V
    damping->set_std_error(0.2);
    damping->set_normalization(v1::L_OVER_2V);
    damping->set_is_rate(true);
    auto* stiffness = r.add_derivatives();
    stiffness->set_name("Cm_alpha");
    stiffness->set_method("integral");
    stiffness->set_value(-mach);
    stiffness->set_normalization(v1::L_OVER_2V);
    // The store keeps one convention and converts only on the way out: a
    // rate per L/2V is refused, and the case is left as it was.
    const absl::StatusOr<v1::CaseEvent> refused = cases_->Succeed(id, r);
    EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(refused.status().message()),
                HasSubstr("Cm_q_plus_alphadot (integral) is per L/2V"));
    EXPECT_EQ(cases_->Get(id)->state(), v1::QUEUED);
    damping->set_value(-mach);  // per q·L/V
    damping->set_std_error(0.1);
    damping->set_normalization(v1::L_OVER_V);
    ASSERT_TRUE(cases_->Succeed(id, r).ok());
    ids.push_back(id);
  }
  auto stored = derivatives_->Get(ids[1], v1::NORMALIZATION_UNSPECIFIED);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(cases_->Get(ids[1])->state(), v1::SUCCEEDED);
  ASSERT_EQ(stored->derivatives_size(), 2);
  EXPECT_DOUBLE_EQ(stored->derivatives(0).value(), -2.5);  // per L/V
  EXPECT_DOUBLE_EQ(stored->derivatives(0).std_error(), 0.1);
  EXPECT_DOUBLE_EQ(stored->derivatives(1).value(), -2.5);  // static: as is
  EXPECT_EQ(stored->cycles_used(), 3u);
  auto doubled = derivatives_->Get(ids[1], v1::L_OVER_2V);
  EXPECT_DOUBLE_EQ(doubled->derivatives(0).value(), -5.0);
  EXPECT_DOUBLE_EQ(doubled->derivatives(1).value(), -2.5);

  v1::QueryDerivativesRequest q;
  q.set_geometry_family(v1::OGIVE_CYLINDER);
  q.mutable_mach()->set_min(2.0);
  q.add_names("Cm_q_plus_alphadot");
  auto rows = derivatives_->Query(q, 100);
  ASSERT_TRUE(rows.ok()) << rows.status();
  ASSERT_EQ(rows->rows_size(), 2);
  EXPECT_DOUBLE_EQ(rows->rows(0).mach(), 2.5);
  EXPECT_DOUBLE_EQ(rows->rows(1).derivative().value(), -3.5);
  (*q.mutable_geometry_parameters())["ogive_cylinder.total_length_calibers"]
      .set_min(6);
  EXPECT_EQ(derivatives_->Query(q, 100)->rows_size(), 0);
  // Pages of one row cover the same rows.
  v1::QueryDerivativesRequest all;
  auto page = derivatives_->Query(all, 4);
  EXPECT_EQ(page->rows_size(), 4);
  all.set_page_token(page->next_page_token());
  auto rest = derivatives_->Query(all, 4);
  EXPECT_EQ(rest->rows_size(), 2);
  EXPECT_TRUE(rest->next_page_token().empty());
}

// The quality of a result goes into the store with each derivative, comes
// back on Get and Query, and filters a query: a design team can keep
// results whose inner iterations did not converge out of a sweep.
TEST_F(CaseStoreTest, ResultQualityIsStoredAndFiltersQueries) {
  std::vector<int64_t> ids;
  for (v1::ResultQuality quality :
       {v1::ITERATIONS_CONVERGED, v1::ITERATIONS_UNCONVERGED}) {
    const int64_t id =
        Id(*cases_->Insert(Case(v1::ResultQuality_Name(quality))));
    v1::GetDerivativesResponse r;
    auto* d = r.add_derivatives();
    d->set_name("Cm_q_plus_alphadot");
    d->set_method("integral");
    d->set_value(-10.0);
    d->set_is_rate(true);
    d->set_normalization(v1::L_OVER_V);
    d->mutable_provenance()->set_quality(quality);
    d->mutable_provenance()->set_solves(96);
    d->mutable_provenance()->set_unconverged_solves(
        quality == v1::ITERATIONS_CONVERGED ? 0 : 93);
    ASSERT_TRUE(cases_->Succeed(id, r).ok());
    ids.push_back(id);
  }
  auto stored = derivatives_->Get(ids[1], v1::NORMALIZATION_UNSPECIFIED);
  ASSERT_TRUE(stored.ok()) << stored.status();
  const v1::Provenance& p = stored->derivatives(0).provenance();
  EXPECT_EQ(p.quality(), v1::ITERATIONS_UNCONVERGED);
  EXPECT_EQ(p.solves(), 96u);
  EXPECT_EQ(p.unconverged_solves(), 93u);
  v1::QueryDerivativesRequest q;
  q.add_names("Cm_q_plus_alphadot");
  EXPECT_EQ(derivatives_->Query(q, 100)->rows_size(), 2);
  q.add_qualities(v1::ITERATIONS_CONVERGED);
  auto converged = derivatives_->Query(q, 100);
  ASSERT_TRUE(converged.ok()) << converged.status();
  ASSERT_EQ(converged->rows_size(), 1);
  EXPECT_EQ(converged->rows(0).derivative().provenance().case_id(),
            FormatCaseId(ids[0]));
  q.add_qualities(v1::ITERATIONS_UNCONVERGED);
  EXPECT_EQ(derivatives_->Query(q, 100)->rows_size(), 2);
}

// Euler and RANS results of one condition sit side by side: each row says
// its flow model, and the model filters a query.
TEST_F(CaseStoreTest, FlowModelComesWithEachRowAndFiltersQueries) {
  for (v1::FlowSpec::Model model :
       {v1::FlowSpec::EULER, v1::FlowSpec::RANS_SA, v1::FlowSpec::LAMINAR}) {
    NewCase c = Case(v1::FlowSpec::Model_Name(model));
    c.index.flow_model = model;
    const int64_t id = Id(*cases_->Insert(c));
    v1::GetDerivativesResponse r;
    auto* d = r.add_derivatives();
    d->set_name("Cm_alpha");
    d->set_method("integral");
    d->set_value(-1.0 - static_cast<int>(model));
    d->set_normalization(v1::L_OVER_V);
    ASSERT_TRUE(cases_->Succeed(id, r).ok());
  }
  v1::QueryDerivativesRequest q;
  auto all = derivatives_->Query(q, 100);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->rows_size(), 3);
  EXPECT_EQ(all->rows(0).flow_model(), v1::FlowSpec::EULER);
  EXPECT_EQ(all->rows(1).flow_model(), v1::FlowSpec::RANS_SA);
  EXPECT_EQ(all->rows(2).flow_model(), v1::FlowSpec::LAMINAR);
  q.add_flow_models(v1::FlowSpec::RANS_SA);
  auto rans = derivatives_->Query(q, 100);
  ASSERT_EQ(rans->rows_size(), 1);
  EXPECT_DOUBLE_EQ(rans->rows(0).derivative().value(), -4.0);
  q.add_flow_models(v1::FlowSpec::EULER);
  EXPECT_EQ(derivatives_->Query(q, 100)->rows_size(), 2);
}

// SA and SA-comp are both RANS_SA; the row says which, and the filter
// keeps them apart (their base pressures differ by a third).
TEST_F(CaseStoreTest, CompressibilityCorrectionComesWithEachRowAndFilters) {
  for (bool comp : {false, true}) {
    NewCase c = Case(comp ? "sa-comp" : "sa");
    c.index.flow_model = v1::FlowSpec::RANS_SA;
    c.index.sa_compressibility_correction = comp;
    const int64_t id = Id(*cases_->Insert(c));
    v1::GetDerivativesResponse r;
    auto* d = r.add_derivatives();
    d->set_name("Cm_alpha");
    d->set_method("integral");
    d->set_value(comp ? -2.0 : -1.0);
    d->set_normalization(v1::L_OVER_V);
    ASSERT_TRUE(cases_->Succeed(id, r).ok());
  }
  v1::QueryDerivativesRequest q;
  auto all = derivatives_->Query(q, 100);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->rows_size(), 2);
  EXPECT_FALSE(all->rows(0).sa_compressibility_correction());
  EXPECT_TRUE(all->rows(1).sa_compressibility_correction());
  q.set_sa_compressibility_correction(true);
  auto comp = derivatives_->Query(q, 100);
  ASSERT_TRUE(comp.ok()) << comp.status();
  ASSERT_EQ(comp->rows_size(), 1);
  EXPECT_DOUBLE_EQ(comp->rows(0).derivative().value(), -2.0);
  q.set_sa_compressibility_correction(false);
  q.add_flow_models(v1::FlowSpec::RANS_SA);
  auto standard = derivatives_->Query(q, 100);
  ASSERT_TRUE(standard.ok()) << standard.status();
  ASSERT_EQ(standard->rows_size(), 1);
  EXPECT_DOUBLE_EQ(standard->rows(0).derivative().value(), -1.0);
}

TEST_F(CaseStoreTest, ConcurrentWritersAndReadersNeverSeeBusy) {
  std::vector<std::thread> threads;
  std::atomic<int> failures{0};
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int n = 0; n < 40; ++n) {
        auto c = cases_->Insert(Case(std::to_string(t * 1000 + n)));
        if (!c.ok()) ++failures;
        if (!cases_->List({}, 10).ok()) ++failures;
        if (c.ok()) {
          v1::CaseEvent e;
          e.set_message("x");
          if (!cases_->Append(Id(*c), e).ok()) ++failures;
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(cases_->IdsInState(v1::QUEUED)->size(), 320u);
}

}  // namespace
}  // namespace dynderiv::server
