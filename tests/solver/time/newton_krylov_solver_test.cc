// Newton–Krylov against the theory of Newton's method: with a tight linear
// solve and an unbounded CFL, the residual falls quadratically (each
// iteration at least squares the relative residual, up to a constant),
// where the line-implicit defect correction falls linearly; results do not
// depend on the number of threads.
#include "solver/time/newton_krylov_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "solver/time/line_implicit_solver.h"
#include "solver/time/lu_sgs.h"
#include "solver/time/pseudo_time.h"
#include "tests/solver/time/time_test_problem.h"

namespace dynderiv::time {
namespace {

using grid::BlockFace;
using testing::DualTimeStep;
using testing::Patches;
using testing::Problem;
constexpr auto kSmooth = flow::SchemeOptions::Limiter::kNone;

NewtonKrylovOptions Exact() {
  NewtonKrylovOptions o;
  o.krylov_dimension = 120;
  o.cfl_growth = 2.0;
  o.cfl_max = 1e12;
  o.linear_tolerance = 1e-8;
  o.line = {2, 1, 1.0};
  return o;
}

std::vector<double> Residuals(PseudoTimeSolver& solver, Problem& a,
                              int iterations, double cfl,
                              std::vector<double>* cfls = nullptr) {
  DualTimeStep step(a, 0.2);
  std::vector<double> r;
  for (int it = 0; it < iterations; ++it) {
    auto report = solver.Iterate(a.u, cfl, &step.terms);
    EXPECT_TRUE(report.ok()) << report.status();
    if (!report.ok()) break;
    r.push_back(report->residual);
    if (cfls != nullptr) {
      cfls->push_back(static_cast<NewtonKrylovSolver&>(solver).last_cfl());
    }
  }
  return r;
}

TEST(NewtonKrylovSolverTest,
     ConvergesQuadraticallyWhereDefectCorrectionIsLinear) {
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  NewtonKrylovSolver newton(a.residual, Exact());
  const std::vector<double> r = Residuals(newton, a, 6, 1e4);
  ASSERT_EQ(r.size(), 6u);
  // Quadratic: e[n+1] <= C·e[n]² with e = r/r[0] once in the basin (the
  // first iterations cross the jumps the far field makes at the boundary).
  int quadratic = 0;
  for (size_t n = 1; n + 1 < r.size(); ++n) {
    const double e = r[n] / r[0], next = r[n + 1] / r[0];
    if (next <= 10.0 * e * e) ++quadratic;
    EXPECT_LT(r[n + 1], 0.2 * r[n]) << "iteration " << n + 1;
  }
  EXPECT_LT(r.back(), 1e-9 * r.front());
  EXPECT_GE(quadratic, 2);

  // The line-implicit iteration at the same CFL, with its first-order
  // operator: linear convergence, no iteration squares the error.
  Problem b(Patches(BlockFace::kKMin), kSmooth);
  LineImplicitSolver line(b.residual, {20, 1, 1.0});
  const std::vector<double> s = Residuals(line, b, 6, 1e4);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_GT(s.back(), 1e3 * r.back());
}

TEST(NewtonKrylovSolverTest, DualTimeStepMeetsItsOwnEquation) {
  // With the BDF terms, the converged state solves R(U) + V·(U − Uⁿ)/Δt = 0:
  // the physical-time part of R* cancels R(U) cell by cell.
  Problem a(Patches(BlockFace::kIMin), kSmooth);
  NewtonKrylovSolver newton(a.residual, Exact());
  DualTimeStep step(a, 0.2);
  const PhysicalTimeTerms& terms = step.terms;
  const std::vector<double>& un = step.un;
  double first = 0.0, last = 0.0;
  for (int it = 0; it < 5; ++it) {
    auto report = newton.Iterate(a.u, 1e4, &terms);
    ASSERT_TRUE(report.ok()) << report.status();
    if (it == 0) first = report->residual;
    EXPECT_GT(report->linear_iterations, 0);
  }
  auto final_residual = newton.ResidualNorm(a.u, &terms);
  ASSERT_TRUE(final_residual.ok());
  last = *final_residual;
  EXPECT_LT(last, 1e-10 * first);
  // And the state moved: Uⁿ is not a solution of the step.
  double moved = 0.0;
  for (size_t n = 0; n < un.size(); ++n) {
    moved = std::max(moved, std::abs(a.u[n] - un[n]));
  }
  EXPECT_GT(moved, 1e-6);
}

TEST(NewtonKrylovSolverTest, SameBitsForAnyNumberOfThreads) {
#ifdef _OPENMP
  NewtonKrylovOptions o;
  o.krylov_dimension = 6;
  o.cfl_growth = 1.0;
  o.cfl_max = 1000.0;
  o.linear_tolerance = 0.1;
  o.line = {2, 10, 0.2};
  const auto states = testing::StatesByThreadCount(
      [&o](flow::ResidualEvaluator& r) {
        return std::make_unique<NewtonKrylovSolver>(r, o);
      },
      20.0);
  EXPECT_EQ(states[0], states[1]);
  EXPECT_EQ(states[0], states[2]);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

// With the switch, the first iterations are the line-implicit solver's, bit
// for bit; Newton takes over where their rate falls below the switch's
// factor, and from then on the residual falls faster than theirs. Once
// Newton gains less than the line rate twice running (here at round-off,
// where nothing gains), line iterations finish the step.
TEST(NewtonKrylovSolverTest, SwitchesFromLineIterationsWhenTheyStall) {
  NewtonKrylovOptions o = Exact();
  o.newton_switch = 0.5;
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  NewtonKrylovSolver hybrid(a.residual, o);
  Problem b(Patches(BlockFace::kKMin), kSmooth);
  LineImplicitSolver line(b.residual, o.line);
  DualTimeStep step_a(a, 0.2), step_b(b, 0.2);
  std::vector<double> r_hybrid, r_line;
  int switched_at = -1, reverted_at = -1;
  for (int it = 0; it < 16; ++it) {
    auto x = hybrid.Iterate(a.u, 1e4, &step_a.terms);
    auto y = line.Iterate(b.u, 1e4, &step_b.terms);
    ASSERT_TRUE(x.ok() && y.ok());
    r_hybrid.push_back(x->residual);
    r_line.push_back(y->residual);
    if (switched_at < 0 && hybrid.last_was_newton()) switched_at = it;
    if (switched_at >= 0 && reverted_at < 0 && !hybrid.last_was_newton()) {
      reverted_at = it;
    }
    if (switched_at < 0) {
      ASSERT_EQ(a.u, b.u) << "iteration " << it;
      EXPECT_EQ(x->linear_iterations, 0);
    } else if (reverted_at < 0) {
      EXPECT_GT(x->linear_iterations, 0);
    } else {
      EXPECT_FALSE(hybrid.last_was_newton()) << "iteration " << it;
      EXPECT_EQ(x->linear_iterations, 0);
    }
  }
  ASSERT_GE(switched_at, 4);  // three rates are needed first
  // The line rate that triggered it: below a factor 0.5 per iteration.
  const int s = switched_at;
  EXPECT_GT(r_line[s - 1], 0.125 * r_line[s - 4]);
  // Newton to round-off, and only there back to the line iterations.
  ASSERT_GT(reverted_at, s + 2);
  EXPECT_LT(r_hybrid[reverted_at - 2], 1e-12 * r_hybrid[0]);
  EXPECT_GT(r_hybrid[s + 1], 1e-12 * r_hybrid[0]);
  EXPECT_LT(r_hybrid.back(), 1e-3 * r_line.back());
}

// The goal: a rate the switch's factor accepts (0.99 per iteration) still
// hands over to Newton when, at that rate, the target would not be met by
// the cap; with a goal the line iterations can meet, they keep the step.
TEST(NewtonKrylovSolverTest, SwitchesWhenTheLineRateWouldMissTheCap) {
  NewtonKrylovOptions o = Exact();
  o.newton_switch = 0.99;
  auto first_newton = [&](double drop, int cap) {
    Problem a(Patches(BlockFace::kKMin), kSmooth);
    NewtonKrylovSolver hybrid(a.residual, o);
    DualTimeStep step(a, 0.2);
    double r0 = 0.0;
    for (int it = 1; it <= cap; ++it) {
      if (it > 1) hybrid.SetGoal(r0 * std::pow(10.0, -drop), cap - it + 1);
      auto x = hybrid.Iterate(a.u, 1e4, &step.terms);
      EXPECT_TRUE(x.ok()) << x.status();
      if (!x.ok()) return -1;
      if (it == 1) r0 = x->residual;
      if (hybrid.last_was_newton()) return it;
      if (x->residual <= r0 * std::pow(10.0, -drop)) return 0;  // converged
    }
    return 0;
  };
  // Ten orders in twelve iterations: out of reach of the line rate, so
  // Newton from the fifth iteration (the first with three rates).
  EXPECT_EQ(first_newton(10.0, 12), 5);
  // One order in a hundred: the line iterations meet it.
  EXPECT_EQ(first_newton(1.0, 100), 0);

  // Through IterateToConvergence, which tells the goal: converged within a
  // cap the line-implicit solver alone does not meet.
  PseudoTimeControls c;
  c.cfl = 1e4;
  c.max_iterations = 12;
  c.residual_drop = 10.0;
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  NewtonKrylovSolver hybrid(a.residual, o);
  DualTimeStep step_a(a, 0.2);
  auto with_goal = IterateToConvergence(hybrid, a.u, c, &step_a.terms);
  ASSERT_TRUE(with_goal.ok()) << with_goal.status();
  EXPECT_TRUE(with_goal->converged);
  EXPECT_TRUE(hybrid.last_was_newton());
  Problem b(Patches(BlockFace::kKMin), kSmooth);
  LineImplicitSolver line(b.residual, o.line);
  DualTimeStep step_b(b, 0.2);
  auto alone = IterateToConvergence(line, b.u, c, &step_b.terms);
  ASSERT_TRUE(alone.ok()) << alone.status();
  EXPECT_FALSE(alone->converged);
}

TEST(NewtonKrylovSolverTest, CflGrowsAsTheResidualFalls) {
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  NewtonKrylovOptions o = Exact();
  o.cfl_growth = 1.0;
  o.cfl_max = 100.0;
  o.linear_tolerance = 0.1;
  NewtonKrylovSolver solver(a.residual, o);
  std::vector<double> cfl;
  const std::vector<double> r = Residuals(solver, a, 4, 5.0, &cfl);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(cfl[0], 5.0);
  for (int it = 1; it < 4; ++it) {
    ASSERT_LT(r[it], r[it - 1]);
    EXPECT_DOUBLE_EQ(cfl[it], std::min(100.0, 5.0 * r[0] / r[it]))
        << "iteration " << it;
  }
  EXPECT_DOUBLE_EQ(cfl[3], 100.0);  // the cap
}

// A steady solve's first iterations are LU-SGS's at CFL 5, bit for bit,
// until kQuietIterations running have moved no cell's density or pressure
// by more than the update limit; Newton's from then on. (That the start
// makes a solve converge is shown on the blunt cone,
// tests/solver/run/blunt_cone_rans_start_test.cc.)
TEST(NewtonKrylovSolverTest, SteadySolveStartsWithLuSgsUntilNoCellMovesFar) {
  NewtonKrylovOptions o = Exact();
  o.cfl_growth = 1.0;
  o.line.max_relative_change = 0.2;
  // At rest: a rotating box has no steady state without the looping
  // flight's source.
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  a.block.SetPose(flow::RigidPose());
  NewtonKrylovSolver solver(a.residual, o);
  Problem b(Patches(BlockFace::kKMin), kSmooth);
  b.block.SetPose(flow::RigidPose());
  LuSgsSolver lu_sgs(b.residual);
  int start = 0, quiet = 0;
  std::vector<double> r;
  for (int it = 0; it < 200 && r.size() < 3; ++it) {
    const std::vector<double> before = a.u;
    auto x = solver.Iterate(a.u, 20.0, nullptr);
    ASSERT_TRUE(x.ok()) << x.status();
    if (solver.last_was_start()) {
      ASSERT_TRUE(r.empty()) << "a start iteration after Newton's";
      ++start;
      auto y = lu_sgs.Iterate(b.u, NewtonKrylovOptions::kStartCfl, nullptr);
      ASSERT_TRUE(y.ok());
      ASSERT_EQ(a.u, b.u) << "iteration " << it;
      EXPECT_EQ(solver.last_cfl(), NewtonKrylovOptions::kStartCfl);
      quiet = CountLargeChanges(a.block, a.gas, before, a.u, 0.2) > 0
                  ? 0
                  : quiet + 1;
    } else {
      ASSERT_TRUE(solver.last_was_newton());
      r.push_back(x->residual);
    }
  }
  EXPECT_EQ(quiet, NewtonKrylovOptions::kQuietIterations);
  EXPECT_GE(start, NewtonKrylovOptions::kQuietIterations);
  EXPECT_EQ(r.size(), 3u);
}

// Where Newton's residual has not halved in kStallWindow iterations, the
// linear solve tightens tenfold, down to kTightestTolerance; a new step
// starts from the case's tolerance again. (A CFL of 0.02 held fixed makes
// each Newton iteration a small pseudo-time step: a stall by construction.)
TEST(NewtonKrylovSolverTest, LinearSolveTightensWhereNewtonStalls) {
  NewtonKrylovOptions o = Exact();
  o.cfl_growth = 0.0;
  o.linear_tolerance = 0.1;
  Problem a(Patches(BlockFace::kKMin), kSmooth);
  NewtonKrylovSolver solver(a.residual, o);
  DualTimeStep step(a, 0.2);
  std::vector<double> r, tolerance;
  for (int it = 0; it < 70; ++it) {
    tolerance.push_back(solver.linear_tolerance());
    auto x = solver.Iterate(a.u, 0.02, &step.terms);
    ASSERT_TRUE(x.ok()) << x.status();
    r.push_back(x->residual);
  }
  ASSERT_GT(r[20], 0.5 * r[0]) << "not a stall: the test proves nothing";
  // Replays the rule: the mark moves to the first residual below half of
  // it, and 20 iterations without one tighten the solve.
  double mark = INFINITY, expected = 0.1;
  int since = 0, tightened = 0;
  for (size_t n = 0; n < r.size(); ++n) {
    EXPECT_DOUBLE_EQ(tolerance[n], expected) << "iteration " << n;
    if (r[n] < 0.5 * mark) {
      mark = r[n];
      since = 0;
    } else if (++since >= NewtonKrylovOptions::kStallWindow &&
               expected > NewtonKrylovOptions::kTightestTolerance) {
      expected =
          std::max(NewtonKrylovOptions::kTightestTolerance, 0.1 * expected);
      since = 0;
      ++tightened;
    }
  }
  EXPECT_GE(tightened, 2);
  EXPECT_DOUBLE_EQ(solver.linear_tolerance(),
                   NewtonKrylovOptions::kTightestTolerance);
  solver.BeginStep();
  EXPECT_DOUBLE_EQ(solver.linear_tolerance(), 0.1);
}

}  // namespace
}  // namespace dynderiv::time
