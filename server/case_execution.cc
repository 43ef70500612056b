#include "server/case_execution.h"

#include <google/protobuf/util/time_util.h>

#include <algorithm>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "server/case_id.h"
#include "server/derivative_proto.h"
#include "server/server_log.h"
#include "solver/run/case_run.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

namespace fs = std::filesystem;

bool IsUnsteady(spec::MotionKind kind) {
  return kind != spec::MotionKind::kSteady && kind != spec::MotionKind::kRotary;
}

}  // namespace

absl::StatusOr<v1::GetDerivativesResponse> ExecuteCase(
    const CaseExecution& e, RunRecorder& recorder,
    const run::CancelToken& cancel) {
  const std::string name = FormatCaseId(e.case_id);
  std::shared_ptr<spec::ResolvedCase> resolved = e.resolved;
  if (resolved == nullptr) {
    spec::ResolveOptions resolve;
    resolve.grid_limits.max_cells = e.max_cells;
    resolve.files.uploaded_dir = e.uploaded_grid_dir;
    ASSIGN_OR_RETURN(auto built, spec::ResolveCase(e.spec, resolve));
    resolved = std::make_shared<spec::ResolvedCase>(std::move(built));
  }
  const spec::RunPlan* plan = &resolved->plan;
  spec::FlowSetup* setup = &resolved->flow;
  if (setup->threads == 0) setup->threads = e.threads;
  setup->threads = std::min(setup->threads, e.max_threads);
  run::RunControls controls;
  controls.cancel = &cancel;
  controls.observers.push_back(&recorder);
  for (run::RunObserver* o : e.observers) controls.observers.push_back(o);
  controls.spec_fingerprint = resolved->fingerprint;
  if (IsUnsteady(plan->kind) && !e.checkpoint_path.empty()) {
    const fs::path dir = fs::path(e.checkpoint_path).parent_path();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      return absl::InternalError(
          absl::StrCat("cannot create ", dir.string(), ": ", ec.message()));
    }
    controls.checkpoint_path = e.checkpoint_path;
    controls.resume = e.resume;
  }
  LogInfo(name, ": running \"", e.spec.name(), "\" (",
          spec::MotionKindName(plan->kind), ", ", setup->grid.grid.CellCount(),
          " cells, ", setup->threads, " threads)");
  // The reference values and provenance of every derivative this case
  // reports, per cycle (events) and at the end (the store).
  DerivativeContext context;
  context.reference_length = setup->reference_length;
  context.reference_area = setup->reference_area;
  context.moment_center.set_x(e.spec.reference().moment_center().x());
  context.moment_center.set_y(e.spec.reference().moment_center().y());
  context.moment_center.set_z(e.spec.reference().moment_center().z());
  context.provenance.set_case_id(name);
  context.provenance.set_spec_hash(e.spec_hash);
  context.provenance.set_solver_version(e.solver_version);
  context.provenance.set_grid_cells(setup->grid.grid.CellCount());
  recorder.SetDerivativeContext(context);
  auto result = run::RunCase(*setup, *plan, controls);
  RETURN_IF_ERROR(recorder.Finish());
  if (!result.ok()) return result.status();
  if (result->cancelled) return absl::CancelledError("");
  *context.provenance.mutable_time() =
      google::protobuf::util::TimeUtil::GetCurrentTime();
  context.provenance.set_solves(result->solves);
  context.provenance.set_unconverged_solves(result->unconverged_solves);
  context.provenance.set_quality(run::IterationsConverged(*result)
                                     ? v1::ITERATIONS_CONVERGED
                                     : v1::ITERATIONS_UNCONVERGED);
  return DerivativesResponse(result->identification, resolved->estimates,
                             result->warnings, context);
}

}  // namespace dynderiv::server
