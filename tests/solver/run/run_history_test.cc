#include "solver/run/run_history.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/run/history_channels.h"
#include "solver/run/non_finite_load_guard.h"

namespace dynderiv::run {
namespace {

StepSample Sample(int step, double dt, double cm, double drop) {
  StepSample s;
  s.step = step;
  s.t = step * dt;
  s.channels = {{channel::kCm, cm},
                {channel::kCN, 2 * cm},
                {channel::kResidualDrop, drop}};
  return s;
}

TEST(RunHistoryTest, AppendsRowsOfEveryChannel) {
  RunHistory h;
  for (int n = 0; n <= 1000; ++n) h.Append(Sample(n, 0.1, n, 3.0));
  ASSERT_EQ(h.size(), 1001u);
  EXPECT_TRUE(h.view().Validate(1001).ok());
  EXPECT_EQ(h.view().Channel(channel::kCN)[1000], 2000.0);
  EXPECT_EQ(h.view().time()[10], 10 * 0.1);
}

// (lo, hi]: the window's first sample belongs to the cycle before.
TEST(RunHistoryTest, MeanOverAHalfOpenWindow) {
  RunHistory h;
  for (int n = 0; n <= 8; ++n) h.Append(Sample(n, 0.25, n, 3.0));
  // t = 0.25·n; (0.5, 1.5] holds n = 3..6.
  EXPECT_DOUBLE_EQ(h.Mean(channel::kCm, 0.5, 1.5), 4.5);
  EXPECT_DOUBLE_EQ(h.Mean(channel::kCm, -INFINITY, INFINITY), 4.0);
  EXPECT_EQ(h.Mean(channel::kCm, 5.0, 6.0), 0.0);
}

TEST(RunHistoryTest, StepsShortOfTheInnerTargetLeaveOutTheSteadyStart) {
  RunHistory h;
  h.Append(Sample(0, 0.1, 0.0, 1.0));  // the steady start: not a step
  h.Append(Sample(1, 0.1, 0.0, 3.5));
  h.Append(Sample(2, 0.1, 0.0, 2.2));
  h.Append(Sample(3, 0.1, 0.0, 1.7));
  const RunHistory::CappedSteps capped = h.StepsShortOf(3.0);
  EXPECT_EQ(capped.count, 2);
  EXPECT_EQ(capped.steps, 3);
  EXPECT_DOUBLE_EQ(capped.worst_drop, 1.7);
}

// With the inner_converged channel a step counts by it: a step that met
// the residual drop but not the loads' test is not converged.
TEST(RunHistoryTest, StepsShortOfCountTheConvergedFlagWhereRecorded) {
  RunHistory h;
  for (int n = 0; n <= 3; ++n) {
    StepSample s = Sample(n, 0.1, 0.0, 3.5);
    s.channels[channel::kInnerConverged] = n == 2 ? 0.0 : 1.0;
    s.channels[channel::kLoadChange] = n == 2 ? 0.004 : 1e-4;
    h.Append(s);
  }
  const RunHistory::CappedSteps capped = h.StepsShortOf(3.0);
  EXPECT_EQ(capped.count, 1);
  EXPECT_EQ(capped.steps, 3);
  EXPECT_DOUBLE_EQ(capped.worst_drop, 3.5);
  EXPECT_DOUBLE_EQ(capped.worst_load_change, 0.004);
}

// Cm = 0.3·sin(2πn/40): half the range once a cycle is in; before, the
// last step's change times 40/2π, which is the amplitude at the zero
// crossing.
TEST(RunHistoryTest, AmplitudeOfAForcedLoad) {
  RunHistory h;
  const int spc = 40;
  EXPECT_EQ(h.AmplitudeOf(channel::kCm, spc), 0.0);
  h.Append(Sample(0, 0.1, 0.0, 3.0));
  EXPECT_EQ(h.AmplitudeOf(channel::kCm, spc), 0.0);
  const double w = 2 * std::numbers::pi / spc;
  h.Append(Sample(1, 0.1, 0.3 * std::sin(w), 3.0));
  EXPECT_NEAR(h.AmplitudeOf(channel::kCm, spc), 0.3, 0.3 * 1e-2);
  for (int n = 2; n <= 3 * spc; ++n) {
    h.Append(Sample(n, 0.1, 0.5 + 0.3 * std::sin(w * n), 3.0));
  }
  EXPECT_NEAR(h.AmplitudeOf(channel::kCm, spc), 0.3, 1e-12);
  EXPECT_EQ(h.AmplitudeOf("no such channel", spc), 0.0);
}

// A free motion has no cycle: the initial displacement's load bounds it.
TEST(RunHistoryTest, AmplitudeOfAFreeLoad) {
  RunHistory h;
  h.Append(Sample(0, 0.1, -0.2, 3.0));
  h.Append(Sample(1, 0.1, -0.199, 3.0));
  EXPECT_DOUBLE_EQ(h.AmplitudeOf(channel::kCm, 0), 0.2);
  h.Append(Sample(2, 0.1, 0.25, 3.0));
  EXPECT_DOUBLE_EQ(h.AmplitudeOf(channel::kCm, 0), 0.225);
}

// The floor of a step's reference: the largest R*(Uⁿ) over the last cycle,
// never that of the steady start or of step 1.
TEST(RunHistoryTest, ResidualFloorIsTheLastCyclesLargestStepReference) {
  RunHistory h;
  EXPECT_EQ(h.ResidualFloor(4), 0.0);
  const double reference[] = {9.0, 5.0, 0.1, 0.4, 0.2, 0.3, 0.05, 0.1, 0.2};
  for (int n = 0; n < 9; ++n) {
    StepSample s = Sample(n, 0.1, 0.0, 3.0);
    s.channels[channel::kInitialResidual] = reference[n];
    h.Append(s);
    if (n == 2) {
      EXPECT_DOUBLE_EQ(h.ResidualFloor(4), 0.1);
    }
  }
  EXPECT_DOUBLE_EQ(h.ResidualFloor(4), 0.3);  // steps 5..8
  EXPECT_DOUBLE_EQ(h.ResidualFloor(0), 0.4);  // free: steps 2..8
}

TEST(NonFiniteLoadGuardTest, NamesTheStepAndTheCoefficient) {
  NonFiniteLoadGuard guard;
  EXPECT_TRUE(guard.CheckSample(Sample(7, 0.1, -0.02, 3.0)).ok());
  StepSample bad = Sample(7, 0.1, -0.02, 3.0);
  bad.channels[channel::kCm] = NAN;
  const absl::Status s = guard.CheckSample(bad);
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(s.message()),
              testing::AllOf(testing::HasSubstr("physical step 7"),
                             testing::HasSubstr("Cm"),
                             testing::HasSubstr("numerics.cfl")));
}

}  // namespace
}  // namespace dynderiv::run
