#ifndef DYNDERIV_CLIENT_DEFAULTS_COMMAND_H_
#define DYNDERIV_CLIENT_DEFAULTS_COMMAND_H_

#include <CLI/CLI.hpp>
#include <ostream>

namespace dynderiv::client {

// Flags of `dynderiv defaults [--json]`.
struct DefaultsFlags {
  bool json = false;
};

CLI::App* AddDefaultsCommand(CLI::App& app, DefaultsFlags& flags);

// Prints the case defaults table (solver/spec/case_defaults.h): the field,
// the cases it applies to and the value a left-out field takes. Exit 0.
int RunDefaults(const DefaultsFlags& flags, std::ostream& out);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_DEFAULTS_COMMAND_H_
