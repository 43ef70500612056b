#include "solver/run/vtk_snapshot_writer.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/grid/vtk_writer.h"
#include "solver/run/flow_fields.h"

namespace dynderiv::run {

namespace fs = std::filesystem;

void VtkSnapshotWriter::OnSnapshot(int step, double t,
                                   const std::vector<FlowFields>& fields,
                                   const flow::RigidPose& pose) {
  if (!status_.ok()) return;
  const std::vector<grid::StructuredBlock> moved =
      MovedBlocks(setup_.geometry_units_grid.blocks, pose, setup_.moment_centre,
                  setup_.reference_length);
  auto files = grid::WriteVtkBlocks(moved, VtkCellFields(fields), dir_,
                                    absl::StrFormat("flow_%06d", step));
  if (!files.ok()) {
    status_ = files.status();
    return;
  }
  entries_[step] =
      absl::StrFormat("    <DataSet timestep=\"%.17g\" file=\"%s\"/>\n", t,
                      fs::path(files->back()).filename().string());
}

std::map<int, std::string> VtkSnapshotWriter::ExistingEntries() const {
  std::map<int, std::string> all = entries_;
  std::ifstream in(fs::path(dir_) / "flow.pvd");
  std::string line;
  while (std::getline(in, line)) {
    const size_t at = line.find("file=\"flow_");
    if (at == std::string::npos) continue;
    all.emplace(std::atoi(line.c_str() + at + 11), line + "\n");
  }
  return all;
}

absl::Status VtkSnapshotWriter::Finish() {
  if (!status_.ok() || entries_.empty()) return status_;
  std::string pvd =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" "
      "version=\"0.1\">\n  <Collection>\n";
  for (const auto& [step, line] : ExistingEntries()) pvd += line;
  pvd += "  </Collection>\n</VTKFile>\n";
  const fs::path path = fs::path(dir_) / "flow.pvd";
  std::ofstream out(path);
  out << pvd;
  out.close();
  if (!out) {
    return absl::InternalError(absl::StrCat(path.string(), ": write failed"));
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::run
