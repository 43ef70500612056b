#ifndef DYNDERIV_CLIENT_COMPLETION_COMMAND_H_
#define DYNDERIV_CLIENT_COMPLETION_COMMAND_H_

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

namespace dynderiv::client {

// Flags of `dynderiv completion {bash,zsh}`.
struct CompletionFlags {
  std::string shell;
};

CLI::App* AddCompletionCommand(CLI::App& app, CompletionFlags& flags);

// Writes the completion script for flags.shell, generated from `app`'s
// subcommands and options as they are defined (so it cannot fall behind
// them): subcommands, each one's options, and option values where the type
// name says what they are (option_hints.h: {choices}, FILE, DIR).
// REQUIRES: every subcommand has been added to `app`.
int RunCompletion(const CLI::App& app, const CompletionFlags& flags,
                  std::ostream& out);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_COMPLETION_COMMAND_H_
