#ifndef DYNDERIV_SOLVER_RUN_VTK_SNAPSHOT_WRITER_H_
#define DYNDERIV_SOLVER_RUN_VTK_SNAPSHOT_WRITER_H_

#include <map>
#include <string>

#include "absl/status/status.h"
#include "solver/run/run_observer.h"
#include "solver/spec/flow_setup.h"

namespace dynderiv::run {

// The flow of an unsteady run on its moving grid, every N physical steps,
// as DIR/flow_NNNNNN.vts (geometry units, the grid where the body is at
// that step), indexed by DIR/flow.pvd: a ParaView collection with t* as
// the time of each file. A resumed run adds to the collection of the one
// it continues.
class VtkSnapshotWriter : public RunObserver {
 public:
  // REQUIRES: every >= 1; `setup` outlives this object.
  VtkSnapshotWriter(std::string dir, const spec::FlowSetup& setup, int every)
      : dir_(std::move(dir)), setup_(setup), every_(every) {}

  int SnapshotInterval() const override { return every_; }
  void OnSnapshot(int step, double t, const std::vector<FlowFields>& fields,
                  const flow::RigidPose& pose) override;

  // Writes flow.pvd; the first snapshot write error, if any.
  absl::Status Finish();

 private:
  // This run's entries plus those of the .vts files an interrupted run
  // left in flow.pvd.
  std::map<int, std::string> ExistingEntries() const;

  std::string dir_;
  const spec::FlowSetup& setup_;
  int every_;
  std::map<int, std::string> entries_;
  absl::Status status_;
};

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_VTK_SNAPSHOT_WRITER_H_
