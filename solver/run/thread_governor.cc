#include "solver/run/thread_governor.h"

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dynderiv::run {
namespace {

double Seconds(const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; }

int AllowedCores(cpu_set_t* set) {
  CPU_ZERO(set);
  if (sched_getaffinity(0, sizeof(*set), set) != 0) return 0;
  return CPU_COUNT(set);
}

}  // namespace

int ThreadsFor(int requested, int cores, double others) {
  const double free_cores = double(cores) - std::max(0.0, others);
  const int threads = static_cast<int>(std::floor(free_cores + 0.3));
  return std::clamp(threads, 1, requested);
}

ThreadGovernor::ThreadGovernor(int requested,
                               std::chrono::duration<double> interval)
    : requested_(requested), interval_(interval.count()), threads_(requested) {
#ifdef _OPENMP
  before_ = omp_get_max_threads();
  if (requested_ <= 0) requested_ = before_;
#else
  requested_ = 1;
#endif
  requested_ = std::max(1, requested_);
  cpu_set_t set;
  cores_ = std::max(1, AllowedCores(&set));
  Apply(requested_);
  last_ = Take();
}

ThreadGovernor::~ThreadGovernor() {
#ifdef _OPENMP
  omp_set_num_threads(before_);
#endif
}

ThreadGovernor::Sample ThreadGovernor::Take() {
  Sample s;
  s.wall = std::chrono::duration<double>(
               std::chrono::steady_clock::now().time_since_epoch())
               .count();
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return s;
  s.own = Seconds(usage.ru_utime) + Seconds(usage.ru_stime);
  cpu_set_t set;
  if (AllowedCores(&set) <= 0) return s;
  std::ifstream stat("/proc/stat");
  const double tick = 1.0 / double(sysconf(_SC_CLK_TCK));
  bool any = false;
  for (std::string line; std::getline(stat, line);) {
    // "cpuN user nice system idle iowait irq softirq steal ...": the
    // aggregate "cpu " line and other lines are skipped.
    if (line.size() < 4 || line.compare(0, 3, "cpu") != 0 ||
        !std::isdigit(static_cast<unsigned char>(line[3]))) {
      continue;
    }
    std::istringstream in(line.substr(3));
    int cpu = -1;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0,
           softirq = 0, steal = 0;
    in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >>
        steal;
    if (!in || cpu < 0 || cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, &set)) {
      continue;
    }
    s.busy += tick * (user + nice + system + irq + softirq + steal);
    any = true;
  }
  s.valid = any;
  return s;
}

void ThreadGovernor::Apply(int threads) {
  threads_ = threads;
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
}

void ThreadGovernor::Update() {
  if (requested_ <= 1 || !last_.valid) return;
  const double now = std::chrono::duration<double>(
                         std::chrono::steady_clock::now().time_since_epoch())
                         .count();
  if (now - last_.wall < interval_) return;
  const Sample s = Take();
  if (!s.valid) return;
  const double wall = s.wall - last_.wall;
  const double others = ((s.busy - last_.busy) - (s.own - last_.own)) / wall;
  last_ = s;
  const int threads = ThreadsFor(requested_, cores_, others);
  if (threads != threads_) Apply(threads);
}

}  // namespace dynderiv::run
