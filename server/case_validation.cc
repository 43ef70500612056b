#include "server/case_validation.h"

#include "absl/strings/str_cat.h"
#include "server/request_checks.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {

absl::StatusOr<spec::ResolvedCase> CheckCase(const v1::CaseSpec& spec,
                                             const CaseLimits& limits) {
  FieldViolationList violations;
  CheckLabel(spec.name(), "name", 128, violations);
  if (spec.tags_size() > limits.max_tags) {
    violations.Add("tags", absl::StrCat(spec.tags_size(), " entries"),
                   absl::StrCat("at most ", limits.max_tags, " are allowed"));
  }
  for (int i = 0; i < spec.tags_size(); ++i) {
    CheckLabel(spec.tags(i), absl::StrCat("tags[", i, "]"), 64, violations);
  }
  for (const auto& [field, path] :
       {std::pair{"grid.plot3d_file", spec.grid().plot3d_file()},
        std::pair{"grid.cgns_file", spec.grid().cgns_file()}}) {
    if (path.empty()) continue;
    violations.Add(field, absl::StrCat("\"", path.substr(0, 128), "\""),
                   "the daemon reads no file named by a request; upload "
                   "the grid (`dynderiv submit --grid FILE`, UploadGrid) "
                   "and name it by grid.uploaded_grid");
  }
  if (const std::string& sha = spec.grid().uploaded_grid();
      !sha.empty() && !spec::IsSha256Hex(sha)) {
    violations.Add("grid.uploaded_grid",
                   absl::StrCat("\"", sha.substr(0, 80), "\""),
                   "must be the SHA-256 of a grid uploaded to this daemon, 64 "
                   "lower-case hex digits");
  }
  spec::ResolveOptions options;
  options.grid_limits.max_cells = limits.max_cells;
  // The grid only for a spec that is otherwise sound.
  options.build_grid = false;
  auto resolved = spec::ResolveCase(spec, options);
  violations.Add(resolved.status());
  if (!violations.empty()) return violations.ToStatus();
  if (resolved->plan.max_steps > limits.max_steps) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the case may take ", resolved->plan.max_steps,
        " physical steps (identification.max_cycles x numerics."
        "steps_per_cycle, or motion.free.duration / numerics.time_step); "
        "this daemon runs at most ",
        limits.max_steps, " per case"));
  }
  return resolved;
}

absl::StatusOr<ValidatedCase> PrepareCase(spec::ResolvedCase checked,
                                          const CaseLimits& limits) {
  spec::GridLimits grid_limits;
  grid_limits.max_cells = limits.max_cells;
  spec::GridFiles files;
  files.uploaded_dir = limits.uploaded_grid_dir;
  RETURN_IF_ERROR(spec::BuildGrid(checked, grid_limits, files));
  auto index =
      IndexCase(checked.spec, checked.plan, checked.flow.grid.grid.CellCount());
  if (!index.ok()) return index.status();
  return ValidatedCase{std::move(checked), std::move(*index)};
}

absl::StatusOr<ValidatedCase> ValidateCase(const v1::CaseSpec& spec,
                                           const CaseLimits& limits) {
  ASSIGN_OR_RETURN(auto checked, CheckCase(spec, limits));
  return PrepareCase(std::move(checked), limits);
}

}  // namespace dynderiv::server
