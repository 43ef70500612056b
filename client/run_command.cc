#include "client/run_command.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/exit_code.h"
#include "client/output_directory.h"
#include "solver/grid/vtk_writer.h"
#include "solver/run/case_file.h"
#include "solver/run/flow_setup.h"
#include "solver/run/steady_run.h"

namespace dynderiv::client {
namespace {

namespace fs = std::filesystem;

nlohmann::json CoefficientsJson(const loads::Coefficients& c) {
  return {{"CN", c.CN}, {"CA", c.CA}, {"CY", c.CY}, {"Cl", c.Cl},
          {"Cm", c.Cm}, {"Cn", c.Cn}, {"CL", c.CL}, {"CD", c.CD}};
}

absl::Status WriteOutputs(const RunFlags& flags, const run::FlowSetup& setup,
                          const run::SteadyResult& result) {
  if (auto s = MakeOutputDirectory(flags.out_dir); !s.ok()) return s;
  const fs::path dir(flags.out_dir);
  std::ofstream csv(dir / "residuals.csv");
  csv << "iteration,residual\n";
  csv.precision(10);
  for (size_t n = 0; n < result.residual_history.size(); ++n) {
    csv << n + 1 << "," << result.residual_history[n] << "\n";
  }
  csv.close();
  if (!csv) {
    return absl::InternalError(
        absl::StrCat((dir / "residuals.csv").string(), ": write failed"));
  }
  return grid::WriteVtkStructuredGrid(setup.geometry_units_grid.blocks[0],
                                      {{"density", 1, result.density},
                                       {"velocity", 3, result.velocity},
                                       {"pressure", 1, result.pressure},
                                       {"mach", 1, result.mach},
                                       {"cp", 1, result.cp}},
                                      (dir / "flow.vts").string());
}

}  // namespace

CLI::App* AddRunCommand(CLI::App& app, RunFlags& flags) {
  CLI::App* cmd =
      app.add_subcommand("run", "Run a case locally (steady cases for now)");
  cmd->add_option("case", flags.case_file, "Case file (JSON CaseSpec)")
      ->required();
  cmd->add_option("--out", flags.out_dir,
                  "Write residuals.csv and flow.vts here");
  cmd->add_option("--max-cells", flags.max_cells,
                  "Refuse grids with more cells (default 10000000)");
  cmd->add_option("--progress-every", flags.progress_every,
                  "Iterations between progress lines (default 10)");
  cmd->add_flag("--quiet", flags.quiet, "No progress on stderr");
  return cmd;
}

int RunRun(const RunFlags& flags, std::ostream& out, std::ostream& err) {
  auto fail = [&](const absl::Status& s) {
    err << "dynderiv run: error: " << s.message() << "\n";
    return ExitCodeFor(s);
  };
  if (flags.progress_every < 1) {
    return fail(absl::InvalidArgumentError(absl::StrCat(
        "--progress-every ", flags.progress_every, " must be >= 1")));
  }
  auto spec = run::ReadCaseFile(flags.case_file);
  if (!spec.ok()) return fail(spec.status());
  if (spec->motion().kind_case() != v1::MotionSpec::kSteady &&
      spec->motion().kind_case() != v1::MotionSpec::KIND_NOT_SET) {
    return fail(absl::InvalidArgumentError(absl::StrCat(
        flags.case_file,
        ": motion: only steady cases run locally so far; unsteady motions "
        "arrive with the runner")));
  }
  grid::GridLimits limits;
  limits.max_cells = flags.max_cells;
  auto setup = run::MakeFlowSetup(
      *spec, limits, fs::path(flags.case_file).parent_path().string());
  if (!setup.ok()) {
    return fail(absl::Status(
        setup.status().code(),
        absl::StrCat(flags.case_file, ": ", setup.status().message())));
  }
  if (!flags.quiet) {
    err << setup->grid.description << "\n"
        << "iteration   residual     CN           CA           Cm\n";
  }
  auto result = run::RunSteady(
      *setup, [&](int it, double res, const loads::Coefficients& c) {
        if (!flags.quiet && it % flags.progress_every == 0) {
          err << absl::StrFormat("%9d  %.4e  %+.5e  %+.5e  %+.5e\n", it, res,
                                 c.CN, c.CA, c.Cm);
        }
        return true;
      });
  if (!result.ok()) return fail(result.status());
  if (!flags.out_dir.empty()) {
    if (auto s = WriteOutputs(flags, *setup, *result); !s.ok()) {
      return fail(s);
    }
  }
  nlohmann::json doc = {
      {"coefficients", CoefficientsJson(result->coefficients)},
      {"iterations", result->convergence.iterations},
      {"residual_drop", result->convergence.orders_dropped},
      {"converged", result->convergence.converged},
      {"cells", setup->grid.grid.CellCount()}};
  out << doc.dump(2) << "\n";
  return 0;
}

}  // namespace dynderiv::client
