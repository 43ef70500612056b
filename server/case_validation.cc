#include "server/case_validation.h"

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "solver/status/field_violation.h"
#include "solver/status/status_macros.h"

namespace dynderiv::server {
namespace {

bool NameCharacter(char c) {
  return absl::ascii_isalnum(c) || c == ' ' || c == '_' || c == '.' ||
         c == '+' || c == '-' || c == ':' || c == ',' || c == '(' || c == ')';
}

void CheckLabel(const std::string& value, const std::string& field,
                size_t max_length, FieldViolationList& violations) {
  if (value.empty() || value.size() > max_length) {
    violations.Add(field, absl::StrCat(value.size(), " characters"),
                   absl::StrCat("1..", max_length, " are allowed"));
    return;
  }
  for (char c : value) {
    if (!NameCharacter(c)) {
      violations.Add(
          field, absl::StrCat("\"", value.substr(0, 64), "\""),
          absl::StrCat("contains '", absl::CEscape(std::string(1, c)),
                       "'; allowed are letters, digits, space and "
                       "_ . + - : , ( )"));
      return;
    }
  }
}

}  // namespace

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
                   "the daemon generates its grids and reads no file named "
                   "by a request; run grids from files locally with "
                   "`dynderiv run`");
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
  RETURN_IF_ERROR(spec::BuildGrid(checked, grid_limits, ""));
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
