#ifndef DYNDERIV_CLIENT_GRID_COMMAND_H_
#define DYNDERIV_CLIENT_GRID_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace dynderiv::client {

// Flags of `dynderiv grid CASE.json --out DIR [--format F] [--quality]
// [--json] [--max-cells N]`.
struct GridFlags {
  std::string case_file;
  std::string out_dir;
  std::string format = "plot3d-binary";
  bool quality = false;
  bool json = false;
  int64_t max_cells = 10'000'000;
};

CLI::App* AddGridCommand(CLI::App& app, GridFlags& flags);

// Builds the case's grid, writes it to --out (grid.xyz, or grid.vts with the
// cell volumes; boundaries.json with the boundary patches in case-spec JSON)
// and prints a summary, with the quality report under --quality, as text or
// JSON. Exit code 0, 2 for bad input (naming the flag or spec field), 1 for
// other failures.
int RunGrid(const GridFlags& flags, std::ostream& out, std::ostream& err);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_GRID_COMMAND_H_
