#ifndef DYNDERIV_SOLVER_RUN_THREAD_GOVERNOR_H_
#define DYNDERIV_SOLVER_RUN_THREAD_GOVERNOR_H_

#include <chrono>

namespace dynderiv::run {

// The threads a run may use where other processes hold `others` cores of
// the `cores` it may run on: the free ones, at least 1 and at most
// `requested`. A fraction of a core counts as free from 0.7 on, so the
// kernel's few percent never cost a thread.
// REQUIRES: requested >= 1, cores >= 1.
int ThreadsFor(int requested, int cores, double others);

// Sizes the solver's OpenMP team to the cores other processes leave free.
// A thread whose core another process holds makes every barrier of an
// iteration wait for its time slice: 2 threads with one of 2 cores busy ran
// 1.19× the 1-thread time with dynamic schedules (1.57× with static ones),
// so the run is better off without that thread. Since every result is the
// same bits for any thread count, the team can change at any iteration.
//
// Between two calls of Update at least `interval` apart it measures the
// non-idle time of the process's cores (/proc/stat, the cores of its
// affinity mask) and the process's own CPU time (getrusage): the difference
// is the other processes'. Threads of the same process (the daemon's other
// workers) count as its own: the daemon keeps workers × threads within the
// cores itself. Without /proc/stat it leaves the team as requested.
//
// Sets the calling thread's OpenMP team size (omp_set_num_threads), which
// is per thread: each daemon worker has its own.
class ThreadGovernor {
 public:
  // `requested` threads at most (numerics.threads); 0 is OpenMP's default.
  explicit ThreadGovernor(
      int requested,
      std::chrono::duration<double> interval = std::chrono::milliseconds(300));

  // Gives the calling thread back the team size it had before.
  ~ThreadGovernor();
  ThreadGovernor(const ThreadGovernor&) = delete;
  ThreadGovernor& operator=(const ThreadGovernor&) = delete;

  // Measures and resizes the team when `interval` has passed since the
  // last measurement; cheap otherwise (one clock read).
  void Update();

  // The team size set now.
  int threads() const { return threads_; }

 private:
  struct Sample {
    double wall = 0.0;  // s, steady clock
    double own = 0.0;   // s of CPU, this process
    double busy = 0.0;  // s of CPU, non-idle, the process's cores
    bool valid = false;
  };
  static Sample Take();
  void Apply(int threads);

  int requested_;
  int before_ = 1;
  int cores_;
  double interval_;
  Sample last_;
  int threads_;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_THREAD_GOVERNOR_H_
