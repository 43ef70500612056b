#include "client/defaults_command.h"

#include <nlohmann/json.hpp>
#include <string>

#include "absl/strings/str_format.h"
#include "client/option_hints.h"
#include "solver/spec/case_defaults.h"

namespace dynderiv::client {
namespace {

const char* ScopeName(spec::DefaultScope scope) {
  switch (scope) {
    case spec::DefaultScope::kAlways:
      return "every case";
    case spec::DefaultScope::kGeneratedBody:
      return "generated bodies";
    case spec::DefaultScope::kGeneratedSection:
      return "generated sections";
    case spec::DefaultScope::kViscousSection:
      return "generated sections, viscous";
    case spec::DefaultScope::kGeneratedPlate:
      return "generated flat plates";
    case spec::DefaultScope::kTargetYPlus:
      return "viscous, grid.target_y_plus given";
    case spec::DefaultScope::kHalfBody:
      return "generated half bodies";
    case spec::DefaultScope::kFullBody:
      return "generated full bodies";
    case spec::DefaultScope::kNnd:
      return "scheme nnd";
    case spec::DefaultScope::kRoe:
      return "scheme roe";
    case spec::DefaultScope::kHarmonic:
      return "pitch, plunge, flap";
    case spec::DefaultScope::kDualTimeHarmonic:
      return "pitch, plunge, flap by dual_time";
    case spec::DefaultScope::kHarmonicBalance:
      return "pitch, plunge, flap by harmonic_balance";
    case spec::DefaultScope::kFree:
      return "free motion";
    case spec::DefaultScope::kViscous:
      return "viscous models";
    case spec::DefaultScope::kLineImplicit:
      return "inner solvers line_implicit, newton_krylov";
    case spec::DefaultScope::kLuSgs:
      return "inner solver lu_sgs";
    case spec::DefaultScope::kNewtonKrylov:
      return "inner solver newton_krylov";
    case spec::DefaultScope::kRansNewtonKrylov:
      return "newton_krylov with RANS_SA";
    case spec::DefaultScope::kFinnedBody:
      return "finned bodies";
  }
  return "";
}

}  // namespace

CLI::App* AddDefaultsCommand(CLI::App& app, DefaultsFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "defaults",
      "Print the case defaults: the value each left-out field takes");
  cmd->add_flag("--json", flags.json, "JSON output");
  cmd->footer(
      "Examples:\n"
      "  dynderiv defaults\n"
      "  dynderiv defaults --json");
  return cmd;
}

int RunDefaults(const DefaultsFlags& flags, std::ostream& out) {
  if (flags.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const spec::FieldDefault& d : spec::CaseDefaults()) {
      rows.push_back({{"field", std::string(d.path)},
                      {"applies_to", ScopeName(d.scope)},
                      {"default", spec::DefaultValueText(d)}});
    }
    out << nlohmann::json{{"defaults", rows}}.dump(2) << "\n";
    return 0;
  }
  out << absl::StrFormat("%-40s %-22s %s\n", "field", "applies to", "default");
  for (const spec::FieldDefault& d : spec::CaseDefaults()) {
    out << absl::StrFormat("%-40s %-22s %s\n", std::string(d.path),
                           ScopeName(d.scope), spec::DefaultValueText(d));
  }
  return 0;
}

}  // namespace dynderiv::client
