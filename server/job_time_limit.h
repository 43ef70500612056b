#ifndef DYNDERIV_SERVER_JOB_TIME_LIMIT_H_
#define DYNDERIV_SERVER_JOB_TIME_LIMIT_H_

namespace dynderiv::spec {
struct ResolvedCase;
}  // namespace dynderiv::spec

namespace dynderiv::server {

// How a cluster job's time limit follows from its case's cost.
struct TimeLimitPolicy {
  // One inner iteration of one cell on one CPU, seconds: the slowest row
  // of flow_bench (Newton–Krylov, RANS SA, docs/viscous_flow.md), so the
  // limit errs long.
  double seconds_per_cell_iteration = 12e-6;
  // Over the estimate, for a slower node or a busy file system.
  double safety_factor = 2.0;
  int min_minutes = 10;
  int max_minutes = 1440;  // the cap a site sets
};

// The most cell-iterations the case can take: its cells times every
// inner iteration of its steady solves and physical steps.
double MaxCellIterations(const spec::ResolvedCase& resolved);

// Minutes for a job of `cpus` CPUs: the estimate with the safety factor,
// within [min_minutes, max_minutes].
// REQUIRES: cpus >= 1, 1 <= policy.min_minutes <= policy.max_minutes.
int JobTimeLimitMinutes(double cell_iterations, int cpus,
                        const TimeLimitPolicy& policy);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_JOB_TIME_LIMIT_H_
