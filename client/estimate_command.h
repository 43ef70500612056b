#ifndef DYNDERIV_CLIENT_ESTIMATE_COMMAND_H_
#define DYNDERIV_CLIENT_ESTIMATE_COMMAND_H_

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

namespace dynderiv::client {

// Flags of `dynderiv estimate CASE.json [--json]`.
struct EstimateFlags {
  std::string case_file;
  bool json = false;
};

CLI::App* AddEstimateCommand(CLI::App& app, EstimateFlags& flags);

// Prints the engineering estimates of a case (solver/theory) instantly, as
// a table or as {"case": name, "estimates": [...]}, rate derivatives in
// the case's identification.normalization. Exit 0, or 2 for a bad case.
int RunEstimate(const EstimateFlags& flags, std::ostream& out,
                std::ostream& err);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_ESTIMATE_COMMAND_H_
