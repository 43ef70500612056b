#include "client/estimate_command.h"

#include <ostream>

#include "client/error_output.h"
#include "client/exit_code.h"
#include "client/option_hints.h"
#include "client/result_json.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::client {

CLI::App* AddEstimateCommand(CLI::App& app, EstimateFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "estimate",
      "Engineering estimates of a case's derivatives (slender-body and "
      "Newtonian theory for bodies, linear supersonic and piston theory for "
      "thin sections)");
  cmd->add_option("case", flags.case_file, "Case file (JSON CaseSpec)")
      ->required()
      ->type_name(kFileValue);
  cmd->add_flag("--json", flags.json, "machine-readable output");
  cmd->footer(
      "Examples:\n"
      "  dynderiv estimate cases/demo.json\n"
      "  dynderiv estimate cases/sections/biconvex2_m2_h0.25_pitch.json "
      "--json");
  return cmd;
}

int RunEstimate(const EstimateFlags& flags, std::ostream& out,
                std::ostream& err) {
  auto fail = [&](const absl::Status& s) {
    PrintError(err, "estimate", flags.case_file, s);
    return ExitCodeFor(s);
  };
  auto case_spec = spec::ReadCaseFile(flags.case_file);
  if (!case_spec.ok()) return fail(case_spec.status());
  spec::ResolveOptions options;
  options.build_grid = false;  // the theories need none
  auto resolved = spec::ResolveCase(*case_spec, options);
  if (!resolved.ok()) return fail(resolved.status());
  const v1::CaseSpec* spec = &resolved->spec;
  const std::vector<theory::TheoryEstimate>* estimates = &resolved->estimates;
  const ident::Normalization normalization = resolved->plan.normalization;
  if (flags.json) {
    out << nlohmann::json{{"case", spec->name()},
                          {"estimates",
                           EstimatesJson(*estimates, normalization)}}
               .dump(2)
        << "\n";
    return 0;
  }
  out << "case      " << spec->name() << "\n";
  if (estimates->empty()) {
    out << "no estimate applies (the theories need a supersonic freestream)\n";
  }
  for (const theory::TheoryEstimate& t : *estimates) {
    out << "\n" << t.theory << "\n";
    std::vector<ident::IdentifiedDerivative> d;
    for (const auto& x : t.derivatives) {
      d.push_back(ident::ToNormalization(x, normalization));
    }
    PrintDerivativeTable(d, false, out);
    for (const std::string& note : t.notes) out << "  note: " << note << "\n";
  }
  return 0;
}

}  // namespace dynderiv::client
