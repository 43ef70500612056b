// The thread governor leaves the cores other processes hold: the rule, and
// the measurement against a real process spinning on a core.
#include "solver/run/thread_governor.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

TEST(ThreadsForTest, TheFreeCoresWithinOneAndTheRequest) {
  EXPECT_EQ(ThreadsFor(2, 2, 0.0), 2);
  EXPECT_EQ(ThreadsFor(2, 2, 0.05), 2);  // the kernel's few percent
  EXPECT_EQ(ThreadsFor(2, 2, 1.0), 1);   // one core busy
  EXPECT_EQ(ThreadsFor(2, 2, 0.67), 1);  // a third of each, shared with us
  EXPECT_EQ(ThreadsFor(2, 2, 5.0), 1);   // never none
  EXPECT_EQ(ThreadsFor(4, 8, 0.0), 4);   // never more than asked
  EXPECT_EQ(ThreadsFor(8, 8, 3.4), 4);
  EXPECT_EQ(ThreadsFor(8, 8, -1.0), 8);  // a measurement's round-off
}

// A child process spinning on a core (another user's job): the governor
// must see it. Whatever else the machine runs only adds to what it sees.
TEST(ThreadGovernorTest, LeavesTheCoreAnotherProcessHolds) {
#ifdef _OPENMP
  const int cores = omp_get_num_procs();
  if (cores < 2) GTEST_SKIP() << "needs 2 cores";
  const int before = omp_get_max_threads();
  const pid_t busy = fork();
  ASSERT_GE(busy, 0);
  if (busy == 0) {
    volatile unsigned long spin = 0;
    for (;;) spin = spin + 1;
  }
  {
    ThreadGovernor governor(cores, std::chrono::milliseconds(300));
    EXPECT_EQ(governor.threads(), cores);
    EXPECT_EQ(omp_get_max_threads(), cores);
    // The run's own work meanwhile: one thread spinning.
    const auto start = std::chrono::steady_clock::now();
    volatile double x = 0.0;
    while (std::chrono::steady_clock::now() - start <
           std::chrono::milliseconds(700)) {
      for (int n = 0; n < 1000; ++n) x = x + 1.0;
      governor.Update();
    }
    EXPECT_LE(governor.threads(), cores - 1);
    EXPECT_EQ(omp_get_max_threads(), governor.threads());
  }
  kill(busy, SIGKILL);
  waitpid(busy, nullptr, 0);
  // The calling thread gets its team size back.
  EXPECT_EQ(omp_get_max_threads(), before);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
}  // namespace dynderiv::run
