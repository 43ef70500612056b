#include "client/grid_command.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/error_output.h"
#include "client/exit_code.h"
#include "client/option_hints.h"
#include "client/output_directory.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/cgns_file.h"
#include "solver/grid/grid_quality.h"
#include "solver/grid/plot3d.h"
#include "solver/grid/vtk_writer.h"
#include "solver/spec/case_file.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/spec/resolved_case.h"
#include "solver/status/status_macros.h"

namespace dynderiv::client {
namespace {

namespace fs = std::filesystem;

struct GridReport {
  spec::CaseGrid grid;
  grid::GridQuality quality;
  std::vector<std::string> files;
};

std::string FaceKey(grid::BlockFace face) {
  // The case spec's enum spelling, so boundaries.json pastes into a case.
  return absl::AsciiStrToUpper(grid::BlockFaceName(face));
}

nlohmann::json PatchesJson(const grid::StructuredGrid& g) {
  nlohmann::json patches = nlohmann::json::array();
  for (const grid::BoundaryPatch& p : g.patches) {
    nlohmann::json patch = {{"block", p.block},
                            {"face", FaceKey(p.face)},
                            {"kind", grid::BoundaryKindName(p.kind)}};
    if (p.begin != std::array<int, 2>{0, 0} ||
        p.end != std::array<int, 2>{-1, -1}) {
      // The spec's range: an end of 0 runs to the face's edge.
      patch["range"] = {{"begin1", p.begin[0]},
                        {"end1", std::max(p.end[0], 0)},
                        {"begin2", p.begin[1]},
                        {"end2", std::max(p.end[1], 0)}};
    }
    patches.push_back(patch);
  }
  return patches;
}

absl::Status WriteGridFiles(const GridFlags& flags,
                            const std::vector<grid::BlockMetrics>& metrics,
                            GridReport* report) {
  RETURN_IF_ERROR(MakeOutputDirectory(flags.out_dir));
  const fs::path dir(flags.out_dir);
  const auto& blocks = report->grid.grid.blocks;
  if (flags.format == "vtk") {
    std::vector<std::vector<grid::CellField>> volumes;
    for (const grid::BlockMetrics& m : metrics) {
      volumes.push_back({{"volume", 1, m.volume}});
    }
    ASSIGN_OR_RETURN(auto files, grid::WriteVtkBlocks(blocks, volumes,
                                                      dir.string(), "grid"));
    report->files.insert(report->files.end(), files.begin(), files.end());
  } else if (flags.format == "cgns") {
    // Conditions and connectivity travel inside the file.
    const std::string path = (dir / "grid.cgns").string();
    RETURN_IF_ERROR(grid::WriteCgnsGrid(report->grid.grid, nullptr, path));
    report->files.push_back(path);
    return absl::OkStatus();
  } else {
    const std::string path = (dir / "grid.xyz").string();
    RETURN_IF_ERROR(grid::WritePlot3d(blocks, path,
                                      flags.format == "plot3d-ascii"
                                          ? grid::Plot3dFormat::kAscii
                                          : grid::Plot3dFormat::kBinary));
    report->files.push_back(path);
  }
  const std::string boundaries = (dir / "boundaries.json").string();
  std::ofstream bout(boundaries);
  bout << nlohmann::json{{"boundaries", PatchesJson(report->grid.grid)}}.dump(2)
       << "\n";
  bout.close();
  if (!bout) {
    return absl::InternalError(absl::StrCat(boundaries, ": write failed"));
  }
  report->files.push_back(boundaries);
  return absl::OkStatus();
}

absl::StatusOr<GridReport> MakeGrid(const GridFlags& flags) {
  if (flags.format != "plot3d-binary" && flags.format != "plot3d-ascii" &&
      flags.format != "vtk" && flags.format != "cgns") {
    return absl::InvalidArgumentError(absl::StrCat(
        "--format '", flags.format,
        "' is not known; allowed: plot3d-ascii, plot3d-binary, vtk, cgns"));
  }
  if (flags.max_cells < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--max-cells ", flags.max_cells, " must be >= 1"));
  }
  ASSIGN_OR_RETURN(auto case_spec, spec::ReadCaseFile(flags.case_file));
  // The grid's part of the case, with the run's defaults; the grid may
  // have several blocks (the flow solver's limit is not this command's).
  spec::ResolveOptions options;
  options.build_grid = false;
  options.grid_only = true;
  auto resolved = spec::ResolveCase(case_spec, options);
  if (!resolved.ok()) {
    return WithMessagePrefix(resolved.status(), flags.case_file);
  }
  spec::GridLimits limits;
  limits.max_cells = flags.max_cells;
  spec::GridFiles files;
  files.case_dir = fs::path(flags.case_file).parent_path().string();
  auto grid = spec::BuildCaseGrid(resolved->spec, limits, files);
  if (!grid.ok()) return WithMessagePrefix(grid.status(), flags.case_file);
  GridReport report;
  report.grid = std::move(*grid);
  std::vector<grid::BlockMetrics> metrics;
  for (const grid::StructuredBlock& b : report.grid.grid.blocks) {
    metrics.push_back(grid::ComputeMetrics(b));
  }
  report.quality = grid::AssessQuality(report.grid.grid, metrics);
  RETURN_IF_ERROR(WriteGridFiles(flags, metrics, &report));
  return report;
}

nlohmann::json QualityJson(const grid::GridQuality& q) {
  return {{"cells", q.cells},
          {"total_volume", q.total_volume},
          {"min_volume", q.min_volume},
          {"max_volume", q.max_volume},
          {"non_positive_volumes", q.non_positive_volumes},
          {"max_aspect_ratio", q.max_aspect_ratio},
          {"max_growth_ratio", q.max_growth_ratio},
          {"min_orthogonality_deg", q.min_orthogonality_deg},
          {"max_closure_error", q.max_closure_error},
          {"degenerate_faces", q.degenerate_faces}};
}

void PrintText(const GridFlags& flags, const GridReport& r, std::ostream& out) {
  out << r.grid.description << "\n";
  const auto& blocks = r.grid.grid.blocks;
  for (size_t b = 0; b < blocks.size(); ++b) {
    out << absl::StrFormat("  block %d: %d x %d x %d points, %d cells\n", b,
                           blocks[b].ni(), blocks[b].nj(), blocks[b].nk(),
                           blocks[b].CellCount());
  }
  for (const grid::BoundaryPatch& p : r.grid.grid.patches) {
    std::string range;
    if (p.begin != std::array<int, 2>{0, 0} ||
        p.end != std::array<int, 2>{-1, -1}) {
      const auto end = [](int e) {
        return e < 0 ? std::string("end") : absl::StrCat(e);
      };
      range = absl::StrFormat("  cells [%d, %s) x [%d, %s)", p.begin[0],
                              end(p.end[0]), p.begin[1], end(p.end[1]));
    }
    out << absl::StrFormat("  block %d %-6s %s%s\n", p.block,
                           grid::BlockFaceName(p.face),
                           grid::BoundaryKindName(p.kind), range);
  }
  for (const std::string& f : r.files) out << "  wrote " << f << "\n";
  if (!flags.quality) return;
  const grid::GridQuality& q = r.quality;
  out << "quality\n"
      << absl::StrFormat("  cells                  %d\n", q.cells)
      << absl::StrFormat(
             "  volume                 min %.4g  max %.4g  "
             "total %.6g\n",
             q.min_volume, q.max_volume, q.total_volume)
      << absl::StrFormat("  non-positive volumes   %d\n",
                         q.non_positive_volumes)
      << absl::StrFormat("  max aspect ratio       %.4g\n", q.max_aspect_ratio)
      << absl::StrFormat("  max growth ratio       %.4g\n", q.max_growth_ratio)
      << absl::StrFormat("  min orthogonality      %.2f deg\n",
                         q.min_orthogonality_deg)
      << absl::StrFormat("  max closure error      %.2e (|sum S| / sum |S|)\n",
                         q.max_closure_error)
      << absl::StrFormat("  degenerate (axis) faces %d\n", q.degenerate_faces);
}

}  // namespace

CLI::App* AddGridCommand(CLI::App& app, GridFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "grid", "Generate (or load) a case's grid, write it and report quality");
  cmd->add_option("case", flags.case_file, "Case file (JSON CaseSpec)")
      ->required()
      ->type_name(kFileValue);
  cmd->add_option("--out", flags.out_dir, "Output directory")
      ->required()
      ->type_name(kDirectoryValue);
  cmd->add_option("--format", flags.format,
                  "plot3d-binary (default), plot3d-ascii, vtk or cgns "
                  "(the boundary conditions and interfaces inside)")
      ->type_name(
          ChoiceValue({"plot3d-binary", "plot3d-ascii", "vtk", "cgns"}));
  cmd->add_flag("--quality", flags.quality, "Print the grid quality report");
  cmd->add_flag("--json", flags.json, "Machine-readable output");
  cmd->add_option("--max-cells", flags.max_cells,
                  "Refuse grids with more cells (default 10000000)");
  cmd->footer(
      "Examples:\n"
      "  dynderiv grid cases/demo.json --out out/grid --quality\n"
      "  dynderiv grid cases/demo.json --out out/grid --format vtk --json");
  return cmd;
}

int RunGrid(const GridFlags& flags, std::ostream& out, std::ostream& err) {
  absl::StatusOr<GridReport> report = MakeGrid(flags);
  if (!report.ok()) {
    PrintError(err, "grid", "", report.status());
    return ExitCodeFor(report.status());
  }
  if (flags.json) {
    nlohmann::json blocks = nlohmann::json::array();
    for (const grid::StructuredBlock& b : report->grid.grid.blocks) {
      blocks.push_back({{"ni", b.ni()},
                        {"nj", b.nj()},
                        {"nk", b.nk()},
                        {"cells", b.CellCount()}});
    }
    nlohmann::json doc = {{"description", report->grid.description},
                          {"cells", report->grid.grid.CellCount()},
                          {"blocks", blocks},
                          {"boundaries", PatchesJson(report->grid.grid)},
                          {"files", report->files}};
    if (flags.quality) doc["quality"] = QualityJson(report->quality);
    out << doc.dump(2) << "\n";
  } else {
    PrintText(flags, *report, out);
  }
  return 0;
}

}  // namespace dynderiv::client
