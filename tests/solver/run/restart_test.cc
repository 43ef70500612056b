// Checkpoint and restart: a run stopped mid-way (by its cancel token, right
// after a checkpoint, or between checkpoints) and resumed gives exactly the
// history and derivatives of an uninterrupted run — for forced and free
// motions, and with another thread count on resume.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "solver/run/case_run.h"
#include "solver/run/checkpoint.h"
#include "solver/spec/case_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

class CancelAtStep : public RunObserver {
 public:
  CancelAtStep(CancelToken& token, int step) : token_(token), step_(step) {}
  void OnProgress(const RunProgress& p) override {
    if (p.step == step_) token_.Cancel();
  }

 private:
  CancelToken& token_;
  int step_;
};

v1::CaseSpec TinyCase(
    const std::string& motion,
    const std::string& methods = R"("integral", "regression")") {
  auto spec = spec::ParseCaseJson(
      R"({"name": "restart", "geometry": {"section": {"shape": "DIAMOND",
          "thickness_ratio": 0.03, "chord": 1}},
          "grid": {"axial": 32, "normal": 16, "wall_spacing": 0.02,
                   "growth_limit": 1.3,
                   "outer_distance": 3},
          "flow": {"mach": 2}, "reference": {"moment_center": {"x": 0.4}},
          "motion": )" +
          motion + R"(,
          "numerics": {"steps_per_cycle": 16, "cfl": 10,
                       "max_inner_iterations": 8, "steady_residual_drop": 2,
                       "checkpoint_interval": 5, "time_step": 0.5},
          "identification": {"min_cycles": 2, "max_cycles": 3,
                             "methods": [)" +
          methods + "]}}",
      "restart");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return *spec;
}

CaseResult RunTiny(const v1::CaseSpec& spec, const std::string& checkpoint,
                   bool resume, int cancel_at, int threads) {
  auto setup = test::ResolvedFlow(spec);
  EXPECT_TRUE(setup.ok()) << setup.status();
  setup->threads = threads;
  auto plan = test::ResolvedPlan(spec);
  EXPECT_TRUE(plan.ok()) << plan.status();
  CancelToken token;
  CancelAtStep cancel(token, cancel_at);
  RunControls controls;
  controls.cancel = &token;
  controls.observers = {&cancel};
  controls.checkpoint_path = checkpoint;
  controls.resume = resume;
  controls.spec_fingerprint = test::ResolvedFingerprint(spec);
  auto r = RunCase(*setup, *plan, controls);
  if (!r.ok()) {
    ADD_FAILURE() << r.status();
    return CaseResult{};
  }
  return *std::move(r);
}

void ExpectSameRun(const CaseResult& a, const CaseResult& b) {
  ASSERT_EQ(a.history.size(), b.history.size());
  ASSERT_EQ(a.history.ChannelNames(), b.history.ChannelNames());
  for (const std::string& name : a.history.ChannelNames()) {
    EXPECT_EQ(a.history.Channel(name), b.history.Channel(name)) << name;
  }
  ASSERT_EQ(a.identification.derivatives.size(),
            b.identification.derivatives.size());
  for (size_t i = 0; i < a.identification.derivatives.size(); ++i) {
    EXPECT_EQ(a.identification.derivatives[i].value,
              b.identification.derivatives[i].value)
        << a.identification.derivatives[i].name;
  }
}

// Returns the uninterrupted run.
CaseResult CheckRestart(const v1::CaseSpec& spec, int cancel_at) {
  const auto path = testing::Scratch("checkpoint.bin");
  std::filesystem::remove(path);
  const CaseResult whole = RunTiny(spec, "", false, -1, 1);
  EXPECT_FALSE(whole.cancelled);
  if (whole.cancelled) return whole;
  EXPECT_FALSE(whole.identification.derivatives.empty());
  const CaseResult first = RunTiny(spec, path.string(), false, cancel_at, 1);
  EXPECT_TRUE(first.cancelled);
  if (!first.cancelled) return whole;
  EXPECT_LT(first.steps, whole.steps);
  const CaseResult resumed = RunTiny(spec, path.string(), true, -1, 2);
  EXPECT_FALSE(resumed.cancelled);
  ExpectSameRun(whole, resumed);
  return whole;
}

TEST(RestartTest, ForcedPitchContinuesBitForBit) {
  CheckRestart(
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})"),
      22);
}

// Newton–Krylov keeps state across iterations (the CFL growth, its
// preconditioner): each physical step starts it afresh, so a resume at a
// checkpoint repeats the same iterations.
TEST(RestartTest, NewtonKrylovContinuesBitForBit) {
  v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})");
  spec.mutable_numerics()->set_inner_solver("newton_krylov");
  spec.mutable_numerics()->set_max_inner_iterations(4);
  CheckRestart(spec, 22);
}

// A RANS state carries ν̃ after the flow (its own time levels, its own
// extrapolation): the checkpoint holds it, so a resume on two threads
// repeats the one-thread run to the bit.
TEST(RestartTest, SpalartAllmarasContinuesBitForBit) {
  v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})");
  spec.mutable_flow()->set_model(v1::FlowSpec::RANS_SA);
  spec.mutable_flow()->set_reynolds(2e4);
  spec.mutable_grid()->set_wall_spacing(1e-4);
  spec.mutable_grid()->set_normal(40);
  spec.mutable_numerics()->set_max_inner_iterations(4);
  // The default steady drop, not the Euler cases' 2: the drop counts from
  // the impulsive start's residual, 3e5 at this no-slip wall, and 2 orders
  // down (8 iterations) CA was 1.09 on its way to 0.024 (on the algebraic
  // grid, before viscous sections were smoothed). The steps started
  // from that ran away (Cm_q + Cm_α̇ came out +199), and a round-off
  // change of the line solves' products lost positivity at step 48.
  spec.mutable_numerics()->set_steady_residual_drop(6);
  const CaseResult whole = CheckRestart(spec, 22);
  // The friction part of the loads and the first cell's y⁺ are channels
  // of a viscous history, finite at every step, and restart with it
  // (above). (This case's 4 inner iterations after a 2-order steady start
  // leave its layer unconverged: its friction swings ±0.3, so its values
  // are no physics check; the steady plates check IntegrateLoads'
  // friction against Blasius and the TMR.)
  for (const char* name :
       {"CN_friction", "CA_friction", "Cm_friction", "y_plus_max"}) {
    ASSERT_TRUE(whole.history.Has(name)) << name;
    for (double v : whole.history.Channel(name)) {
      EXPECT_TRUE(std::isfinite(v)) << name;
    }
  }
  for (double y_plus : whole.history.Channel("y_plus_max")) {
    EXPECT_GT(y_plus, 0.0);
  }
  // An Euler history has none.
  const CaseResult euler = RunTiny(
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})"),
      "", false, 4, 1);
  EXPECT_FALSE(euler.history.Has("CA_friction"));
}

TEST(RestartTest, FreeVibrationContinuesBitForBit) {
  CheckRestart(TinyCase(R"({"free": {"initial_deg": 2, "inertia": 2,
                   "damping": 0.1, "duration": 20}})",
                        R"("regression")"),
               13);
}

// Stops inside the steady start, at its `iteration`-th iteration.
class CancelAtIteration : public RunObserver {
 public:
  CancelAtIteration(CancelToken& token, int iteration)
      : token_(token), iteration_(iteration) {}
  void OnIteration(int it, double, const loads::Coefficients&) override {
    if (it == iteration_) token_.Cancel();
  }

 private:
  CancelToken& token_;
  int iteration_;
};

// A stop during the steady start leaves no checkpoint of the half-converged
// flow (a resume from it would silently compute other numbers): the next
// run starts over and equals an uninterrupted one.
TEST(RestartTest, StopDuringTheSteadyStartIsNotCheckpointed) {
  const v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.2}})");
  const auto path = testing::Scratch("steady_start_checkpoint.bin");
  std::filesystem::remove(path);
  auto setup = test::ResolvedFlow(spec);
  ASSERT_TRUE(setup.ok());
  auto plan = test::ResolvedPlan(spec);
  ASSERT_TRUE(plan.ok());
  CancelToken token;
  CancelAtIteration cancel(token, 3);
  RunControls controls;
  controls.cancel = &token;
  controls.observers = {&cancel};
  controls.checkpoint_path = path.string();
  controls.spec_fingerprint = test::ResolvedFingerprint(spec);
  auto stopped = RunCase(*setup, *plan, controls);
  ASSERT_TRUE(stopped.ok()) << stopped.status();
  EXPECT_TRUE(stopped->cancelled);
  EXPECT_EQ(stopped->steps, 0);
  EXPECT_EQ(stopped->checkpoint_step, -1);
  EXPECT_FALSE(std::filesystem::exists(path));
  const CaseResult whole = RunTiny(spec, "", false, -1, 1);
  const CaseResult again = RunTiny(spec, path.string(), false, -1, 1);
  EXPECT_GE(again.checkpoint_step, 0);
  ExpectSameRun(whole, again);
}

TEST(RestartTest, ResumingAFinishedRunGivesItsResult) {
  // Converges before max_cycles, with a checkpoint at the converged cycle:
  // a resume must not run on past it.
  v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})");
  spec.mutable_identification()->set_convergence_tolerance(0.1);
  spec.mutable_identification()->set_max_cycles(8);
  spec.mutable_numerics()->set_checkpoint_interval(16);
  const auto path = testing::Scratch("finished.bin");
  std::filesystem::remove(path);
  const CaseResult finished = RunTiny(spec, path.string(), false, -1, 1);
  ASSERT_TRUE(finished.converged);
  ASSERT_LT(finished.steps, 8 * 16);
  const CaseResult again = RunTiny(spec, path.string(), true, -1, 1);
  EXPECT_EQ(again.steps, finished.steps);
  EXPECT_EQ(again.converged, finished.converged);
  ExpectSameRun(finished, again);
}

TEST(RestartTest, UnidentifiableRunSaysWhy) {
  // Two of three cycles discarded as transient leave one, fewer than the
  // three min_cycles asks for: no derivatives, and a warning that says so.
  v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})");
  spec.mutable_identification()->set_min_cycles(3);
  spec.mutable_identification()->set_transient_cycles(2);
  const CaseResult r = RunTiny(spec, "", false, -1, 1);
  EXPECT_TRUE(r.identification.derivatives.empty());
  EXPECT_FALSE(r.converged);
  bool said = false;
  for (const std::string& w : r.warnings) {
    said = said || w.rfind("identification failed: ", 0) == 0;
  }
  EXPECT_TRUE(said);
}

TEST(RestartTest, CheckpointOfAnotherCaseIsRefused) {
  const auto path = testing::Scratch("other.bin");
  v1::CaseSpec spec =
      TinyCase(R"({"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.3}})");
  RunTiny(spec, path.string(), false, 6, 1);
  spec.mutable_flow()->set_mach(2.2);
  auto setup = test::ResolvedFlow(spec);
  auto plan = test::ResolvedPlan(spec);
  RunControls controls;
  controls.checkpoint_path = path.string();
  controls.resume = true;
  controls.spec_fingerprint = test::ResolvedFingerprint(spec);
  auto r = RunCase(*setup, *plan, controls);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(absl::IsFailedPrecondition(r.status())) << r.status();
}

}  // namespace
}  // namespace dynderiv::run
