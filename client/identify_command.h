#ifndef DYNDERIV_CLIENT_IDENTIFY_COMMAND_H_
#define DYNDERIV_CLIENT_IDENTIFY_COMMAND_H_

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/ident/derivative.h"

namespace dynderiv::client {

// Flags of `dynderiv identify`. Optional numbers are read through the
// CLI::Option pointers (set == given on the command line).
struct IdentifyFlags {
  std::string history;
  std::string motion;
  double k = 0.0;
  double amplitude_deg = 0.0;
  double mean_deg = 0.0;
  double inertia = 0.0;
  double damping = 0.0;
  int skip_cycles = -1;
  std::string methods;
  std::string normalization = "L/V";
  bool json = false;

  CLI::Option* k_option = nullptr;
  CLI::Option* amplitude_option = nullptr;
  CLI::Option* mean_option = nullptr;
  CLI::Option* inertia_option = nullptr;
  CLI::Option* damping_option = nullptr;
  CLI::Option* skip_option = nullptr;
};

// Registers the subcommand on `app`; `flags` must outlive parsing.
CLI::App* AddIdentifyCommand(CLI::App& app, IdentifyFlags& flags);

// Runs it: reads the CSV, identifies, prints a table or JSON to `out`.
// Errors go to `err`. Returns the process exit code: 0 on success, 2 for bad
// input (the message names the flag, column or value), 1 otherwise.
int RunIdentify(const IdentifyFlags& flags, std::ostream& out,
                std::ostream& err);

// The `--json` document.
nlohmann::json IdentificationToJson(const ident::IdentificationResult& result,
                                    const std::string& motion);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_IDENTIFY_COMMAND_H_
