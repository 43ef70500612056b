#include "solver/run/run_history.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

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
