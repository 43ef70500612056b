#include "client/estimate_command.h"

#include <ostream>

#include "client/exit_code.h"
#include "client/result_json.h"
#include "solver/run/case_file.h"
#include "solver/run/run_plan.h"
#include "solver/theory/case_estimates.h"

namespace dynderiv::client {

CLI::App* AddEstimateCommand(CLI::App& app, EstimateFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "estimate",
      "Engineering estimates of a case's derivatives (slender-body and "
      "Newtonian theory for bodies, linear supersonic and piston theory for "
      "thin sections)");
  cmd->add_option("case", flags.case_file, "Case file (JSON CaseSpec)")
      ->required();
  cmd->add_flag("--json", flags.json, "machine-readable output");
  return cmd;
}

int RunEstimate(const EstimateFlags& flags, std::ostream& out,
                std::ostream& err) {
  auto fail = [&](const absl::Status& s) {
    err << "dynderiv estimate: error: " << flags.case_file << ": "
        << s.message() << "\n";
    return ExitCodeFor(s);
  };
  auto spec = run::ReadCaseFile(flags.case_file);
  if (!spec.ok()) return fail(spec.status());
  auto estimates = theory::EstimatesForCase(*spec);
  if (!estimates.ok()) return fail(estimates.status());
  const ident::Normalization normalization =
      run::NormalizationOf(spec->identification());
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
