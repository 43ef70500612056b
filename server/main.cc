// dynderivd: the dynderiv job and derivative-database daemon.
#include <pthread.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "server/daemon.h"
#include "server/server_log.h"

namespace {

using dynderiv::server::DaemonConfig;

struct Flags {
  std::string config;
  std::string listen, http, db, data_dir, log_level;
  int workers = 0, threads_per_case = 0;
  bool allow_remote = false;
};

int Run(int argc, char** argv) {
  CLI::App app{"dynderivd - the dynderiv job and derivative-database daemon"};
  app.set_version_flag("--version", "dynderivd " DYNDERIV_VERSION);
  Flags f;
  app.add_option("--config", f.config, "JSON config file (flags override it)");
  app.add_option("--listen", f.listen,
                 "gRPC address (default 127.0.0.1:50051)");
  app.add_option("--http", f.http,
                 "HTTP address of the web report (default 127.0.0.1:8080)");
  app.add_option("--db", f.db, "SQLite database file");
  app.add_option("--data-dir", f.data_dir, "Directory for checkpoints");
  app.add_option("--workers", f.workers, "Cases run at once");
  app.add_option("--threads-per-case", f.threads_per_case,
                 "OpenMP threads of each case");
  app.add_flag("--allow-remote", f.allow_remote,
               "Allow listening beyond loopback (needs tokens)");
  app.add_option("--log-level", f.log_level, "debug, info, warning or error");
  CLI11_PARSE(app, argc, argv);

  DaemonConfig config;
  if (!f.config.empty()) {
    auto loaded = dynderiv::server::LoadDaemonConfig(f.config);
    if (!loaded.ok()) {
      std::cerr << "dynderivd: " << loaded.status().message() << "\n";
      return 2;
    }
    config = *std::move(loaded);
  }
  if (!f.listen.empty()) config.listen = f.listen;
  if (app.count("--http") > 0) config.http = f.http;
  if (!f.db.empty()) config.db = f.db;
  if (!f.data_dir.empty()) config.data_dir = f.data_dir;
  if (f.workers != 0) config.workers = f.workers;
  if (f.threads_per_case != 0) config.threads_per_case = f.threads_per_case;
  if (f.allow_remote) config.allow_remote = true;
  if (!f.log_level.empty()) config.log_level = f.log_level;
  if (auto s = dynderiv::server::ValidateDaemonConfig(config); !s.ok()) {
    std::cerr << "dynderivd: " << s.message() << "\n";
    return 2;
  }
  dynderiv::server::SetLogLevel(
      *dynderiv::server::ParseLogLevel(config.log_level));

  // SIGTERM and SIGINT are taken by sigwait below, in no other thread:
  // block them before any thread starts so every thread inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto daemon = dynderiv::server::Daemon::Start(config);
  if (!daemon.ok()) {
    dynderiv::server::LogError("cannot start: ", daemon.status().message());
    return 1;
  }
  int signal = 0;
  sigwait(&stop_signals, &signal);
  dynderiv::server::LogInfo("received ",
                            signal == SIGTERM ? "SIGTERM" : "SIGINT");
  (*daemon)->Drain();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "dynderivd: internal error: " << e.what() << "\n";
    return 1;
  }
}
