#ifndef DYNDERIV_SERVER_CASE_EXECUTION_H_
#define DYNDERIV_SERVER_CASE_EXECUTION_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "dynderiv/v1/service.pb.h"
#include "server/run_recorder.h"
#include "solver/run/cancel_token.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::server {

// One stored case as it runs, wherever it runs: a worker thread of the
// daemon, or a `dynderiv worker` on a cluster node. Both go through
// ExecuteCase, so their derivatives are the same bit for bit.
struct CaseExecution {
  int64_t case_id = 0;
  v1::CaseSpec spec;
  std::string spec_hash;
  std::string solver_version;
  // Solver threads for a case whose numerics.threads is 0; either is
  // capped at max_threads.
  int threads = 1;
  int max_threads = 1;
  uint64_t max_cells = 0;
  // Where grid.uploaded_grid's files are.
  std::string uploaded_grid_dir;
  // Unsteady runs write it (and continue from it with `resume`).
  std::string checkpoint_path;
  bool resume = false;
  // The grid built at submission; null: the spec is resolved here.
  std::shared_ptr<spec::ResolvedCase> resolved;
  // Watch the run beside the recorder.
  std::vector<run::RunObserver*> observers;
};

// Runs the case with `recorder` watching and returns its stored result
// (derivatives, estimates, provenance). CANCELLED when `cancel` stopped it
// (with its checkpoint written), the recorder's error when the record
// could not be kept, else the run's error.
absl::StatusOr<v1::GetDerivativesResponse> ExecuteCase(
    const CaseExecution& execution, RunRecorder& recorder,
    const run::CancelToken& cancel);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_EXECUTION_H_
