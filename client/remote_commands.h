#ifndef DYNDERIV_CLIENT_REMOTE_COMMANDS_H_
#define DYNDERIV_CLIENT_REMOTE_COMMANDS_H_

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "client/server_connection.h"

namespace dynderiv::client {

// The subcommands that talk to dynderivd: submit, list, show, watch,
// cancel, results, history, query, health, grids. Human tables on stdout by
// default, --json for scripts, progress on stderr, exit codes of
// server_connection.h.
class RemoteCommands {
 public:
  explicit RemoteCommands(CLI::App& app);
  // The exit code of the parsed remote subcommand; -1 if none was parsed.
  int RunParsed(std::ostream& out, std::ostream& err);
  // --json was given (before or after the subcommand).
  bool json() const { return connection_.json; }

 private:
  int Grids(ServerConnection& connection, bool json, std::ostream& out,
            std::ostream& err);

  ConnectionFlags connection_;
  // submit
  std::vector<std::string> case_files_;
  int priority_ = 0;
  std::vector<std::string> tags_;
  bool wait_ = false;
  bool force_ = false;
  std::string grid_file_;
  // grids
  std::string sha256_;
  // list
  std::vector<std::string> states_;
  std::string name_contains_;
  uint32_t limit_ = 50;
  // show, watch, cancel, results, history
  std::string id_;
  uint64_t after_ = 0;
  std::string normalization_ = "L/V";
  std::vector<std::string> channels_;
  uint32_t stride_ = 1;
  bool csv_ = false;
  // query
  std::string family_;
  std::string mach_, alpha_, k_, amplitude_, cg_;
  std::vector<std::string> parameters_;
  std::vector<std::string> names_, methods_, models_, time_methods_;
  bool converged_only_ = false;
  std::string sa_comp_;  // "", "true" or "false"

  CLI::App* submit_ = nullptr;
  CLI::App* list_ = nullptr;
  CLI::App* show_ = nullptr;
  CLI::App* watch_ = nullptr;
  CLI::App* cancel_ = nullptr;
  CLI::App* results_ = nullptr;
  CLI::App* history_ = nullptr;
  CLI::App* query_ = nullptr;
  CLI::App* health_ = nullptr;
  CLI::App* grids_ = nullptr;
  CLI::App* grids_upload_ = nullptr;
  CLI::App* grids_show_ = nullptr;
  CLI::App* grids_delete_ = nullptr;
};

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_REMOTE_COMMANDS_H_
