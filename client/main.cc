// dynderiv: the command-line client.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "client/completion_command.h"
#include "client/defaults_command.h"
#include "client/estimate_command.h"
#include "client/grid_command.h"
#include "client/identify_command.h"
#include "client/remote_commands.h"
#include "client/run_command.h"
#include "client/worker_command.h"

#ifndef DYNDERIV_VERSION
#define DYNDERIV_VERSION "0.0.0"
#endif

namespace {

int Run(int argc, char** argv) {
  CLI::App app{"dynderiv - dynamic stability derivatives"};
  app.set_version_flag("--version", "dynderiv " DYNDERIV_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  dynderiv run cases/demo.json --out out/demo\n"
      "  dynderiv submit cases/demo.json --wait --server cfd1:50051\n"
      "  dynderiv query --family SECTION --mach 2 --name Cm_q_plus_alphadot\n"
      "  source <(dynderiv completion bash)\n"
      "`dynderiv COMMAND --help` has each command's options and examples.");
  dynderiv::client::IdentifyFlags identify;
  CLI::App* identify_cmd = dynderiv::client::AddIdentifyCommand(app, identify);
  dynderiv::client::GridFlags grid;
  CLI::App* grid_cmd = dynderiv::client::AddGridCommand(app, grid);
  dynderiv::client::RunFlags run;
  CLI::App* run_cmd = dynderiv::client::AddRunCommand(app, run);
  dynderiv::client::EstimateFlags estimate;
  CLI::App* estimate_cmd = dynderiv::client::AddEstimateCommand(app, estimate);
  dynderiv::client::DefaultsFlags defaults;
  CLI::App* defaults_cmd = dynderiv::client::AddDefaultsCommand(app, defaults);
  dynderiv::client::RemoteCommands remote(app);
  dynderiv::client::WorkerFlags worker;
  CLI::App* worker_cmd = dynderiv::client::AddWorkerCommand(app, worker);
  dynderiv::client::CompletionFlags completion;
  CLI::App* completion_cmd =
      dynderiv::client::AddCompletionCommand(app, completion);
  CLI11_PARSE(app, argc, argv);
  // A global --json (`dynderiv --json grid …`) applies to the local
  // commands too.
  if (remote.json()) {
    grid.json = estimate.json = identify.json = defaults.json = true;
  }
  if (completion_cmd->parsed()) {
    return dynderiv::client::RunCompletion(app, completion, std::cout);
  }
  if (defaults_cmd->parsed()) {
    return dynderiv::client::RunDefaults(defaults, std::cout);
  }
  if (const int code = remote.RunParsed(std::cout, std::cerr); code >= 0) {
    return code;
  }
  if (estimate_cmd->parsed()) {
    return dynderiv::client::RunEstimate(estimate, std::cout, std::cerr);
  }
  if (identify_cmd->parsed()) {
    return dynderiv::client::RunIdentify(identify, std::cout, std::cerr);
  }
  if (grid_cmd->parsed()) {
    return dynderiv::client::RunGrid(grid, std::cout, std::cerr);
  }
  if (run_cmd->parsed()) {
    return dynderiv::client::RunRun(run, std::cout, std::cerr);
  }
  if (worker_cmd->parsed()) {
    return dynderiv::client::RunWorker(worker, std::cerr);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The library reports errors by status; anything thrown (allocation
  // failure, a CLI11 corner case) still ends with a message, not abort().
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "dynderiv: internal error: " << e.what() << "\n";
    return 1;
  }
}
