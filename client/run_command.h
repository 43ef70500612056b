#ifndef DYNDERIV_CLIENT_RUN_COMMAND_H_
#define DYNDERIV_CLIENT_RUN_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace dynderiv::client {

// Flags of `dynderiv run CASE.json [--out DIR] [--max-cells N] [--quiet]`.
struct RunFlags {
  std::string case_file;
  std::string out_dir;
  int64_t max_cells = 10'000'000;
  bool quiet = false;
  int progress_every = 10;
};

CLI::App* AddRunCommand(CLI::App& app, RunFlags& flags);

// Runs a steady case locally: progress (iteration, residual, coefficients)
// on `err` every --progress-every iterations, the result as JSON on `out`:
// {"coefficients": {...}, "iterations": N, "residual_drop": orders,
// "converged": bool}. With --out, writes residuals.csv and flow.vts (the
// flow field as VTK cell data). Exit 0, 2 for bad input, 1 for a failed
// run (e.g. lost positivity, with the iteration and the cell).
int RunRun(const RunFlags& flags, std::ostream& out, std::ostream& err);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_RUN_COMMAND_H_
