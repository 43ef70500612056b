#ifndef DYNDERIV_SOLVER_RUN_RUN_OBSERVER_H_
#define DYNDERIV_SOLVER_RUN_RUN_OBSERVER_H_

#include <map>
#include <string>

#include "solver/flow/flow_block.h"
#include "solver/ident/derivative.h"
#include "solver/loads/force_integrator.h"
#include "solver/run/flow_fields.h"

namespace dynderiv::run {

// One physical step as the observers see it: the history channels of the
// step (the names of solver/ident/time_history.h plus the solver's own:
// inner_iterations, residual, residual_drop, z, CY, Cl, Cn, CL, CD).
struct StepSample {
  int step = 0;  // 0 is the initial state
  double t = 0.0;
  std::map<std::string, double> channels;
};

// Where a run stands: percent done of the longest the run can take (the
// auto-termination may end it sooner) and the ETA from the mean cost of
// the steps so far.
struct RunProgress {
  int step = 0;
  int max_steps = 0;
  int cycle = 0;  // whole cycles completed (harmonic motions)
  double percent = 0.0;
  double elapsed_s = 0.0;
  double eta_s = 0.0;
  double residual = 0.0;  // final inner residual of the step
};

// Watches a run (PyFR's plugin idea): history writers, progress bars, the
// daemon's store. Called on the runner's thread; keep the work small.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Each pseudo-time iteration of a steady solve (steady and rotary cases,
  // and the initial solution of an unsteady run).
  virtual void OnIteration(int /*iteration*/, double /*residual*/,
                           const loads::Coefficients& /*coefficients*/) {}
  virtual void OnStep(const StepSample& /*sample*/) {}
  virtual void OnProgress(const RunProgress& /*progress*/) {}
  // After each completed cycle whose identification succeeded.
  virtual void OnCycle(int /*cycle*/,
                       const ident::IdentificationResult& /*result*/) {}
  // A checkpoint now holds every step up to `step`.
  virtual void OnCheckpoint(int /*step*/) {}
  // Unsteady runs: every SnapshotInterval() physical steps (0: never), and
  // at step 0, the flow fields (one per block) and the grid's pose at that
  // step.
  virtual int SnapshotInterval() const { return 0; }
  virtual void OnSnapshot(int /*step*/, double /*t*/,
                          const std::vector<FlowFields>& /*fields*/,
                          const flow::RigidPose& /*pose*/) {}
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_RUN_OBSERVER_H_
