#include "server/case_validation.h"

#include "absl/strings/ascii.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "solver/run/flow_setup.h"
#include "solver/run/run_plan.h"

namespace dynderiv::server {
namespace {

bool NameCharacter(char c) {
  return absl::ascii_isalnum(c) || c == ' ' || c == '_' || c == '.' ||
         c == '+' || c == '-' || c == ':' || c == ',' || c == '(' || c == ')';
}

absl::Status CheckLabel(const std::string& value, const std::string& field,
                        size_t max_length) {
  if (value.empty() || value.size() > max_length) {
    return absl::InvalidArgumentError(absl::StrCat(field, " has ", value.size(),
                                                   " characters; 1..",
                                                   max_length, " are allowed"));
  }
  for (char c : value) {
    if (!NameCharacter(c)) {
      return absl::InvalidArgumentError(absl::StrCat(
          field, " = \"", value.substr(0, 64), "\" contains '",
          absl::CEscape(std::string(1, c)),
          "'; allowed are letters, digits, space and _ . + - : , ( )"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<CaseIndex> ValidateCase(const v1::CaseSpec& spec,
                                       const CaseLimits& limits) {
  if (auto s = CheckLabel(spec.name(), "name", 128); !s.ok()) return s;
  if (spec.tags_size() > limits.max_tags) {
    return absl::InvalidArgumentError(
        absl::StrCat("tags has ", spec.tags_size(), " entries; at most ",
                     limits.max_tags, " are allowed"));
  }
  for (int i = 0; i < spec.tags_size(); ++i) {
    if (auto s = CheckLabel(spec.tags(i), absl::StrCat("tags[", i, "]"), 64);
        !s.ok()) {
      return s;
    }
  }
  if (!spec.grid().plot3d_file().empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "grid.plot3d_file = \"", spec.grid().plot3d_file().substr(0, 128),
        "\": the daemon generates its grids and reads no file named by a "
        "request; run grids from files locally with `dynderiv run`"));
  }
  auto plan = run::MakeRunPlan(spec);
  if (!plan.ok()) return plan.status();
  if (plan->max_steps > limits.max_steps) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the case may take ", plan->max_steps,
        " physical steps (identification.max_cycles x numerics."
        "steps_per_cycle, or motion.free.duration / numerics.time_step); "
        "this daemon runs at most ",
        limits.max_steps, " per case"));
  }
  grid::GridLimits grid_limits;
  grid_limits.max_cells = limits.max_cells;
  auto setup = run::MakeFlowSetup(spec, grid_limits, "");
  if (!setup.ok()) return setup.status();
  return IndexCase(spec, *plan, setup->grid.grid.CellCount());
}

}  // namespace dynderiv::server
