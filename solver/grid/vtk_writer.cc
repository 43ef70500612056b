#include "solver/grid/vtk_writer.h"

#include <cstdio>

#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"
#include "solver/grid/output_file.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
namespace {

bool XmlSafe(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!absl::ascii_isalnum(c) && c != '_' && c != '.' && c != '-') {
      return false;
    }
  }
  return true;
}

}  // namespace

absl::Status WriteVtkStructuredGrid(const StructuredBlock& block,
                                    const std::vector<CellField>& cell_data,
                                    const std::string& path) {
  for (const CellField& field : cell_data) {
    if (!XmlSafe(field.name)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "cell field name \"%s\" must be non-empty [A-Za-z0-9_.-]",
          field.name));
    }
    const auto expected =
        static_cast<size_t>(block.CellCount() * field.components);
    if ((field.components != 1 && field.components != 3) ||
        field.values.size() != expected) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "cell field \"%s\" has %d values of %d components; the block has "
          "%d cells",
          field.name, field.values.size(), field.components,
          block.CellCount()));
    }
  }
  ASSIGN_OR_RETURN(auto file, OpenForWriting(path, /*binary=*/false));
  std::FILE* f = file.get();
  const std::string extent = absl::StrFormat("0 %d 0 %d 0 %d", block.ni() - 1,
                                             block.nj() - 1, block.nk() - 1);
  std::fprintf(f,
               "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"StructuredGrid\" version=\"1.0\" "
               "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
               "  <StructuredGrid WholeExtent=\"%s\">\n"
               "    <Piece Extent=\"%s\">\n",
               extent.c_str(), extent.c_str());
  std::fprintf(f, "      <CellData>\n");
  for (const CellField& field : cell_data) {
    std::fprintf(f,
                 "        <DataArray type=\"Float64\" Name=\"%s\" "
                 "NumberOfComponents=\"%d\" format=\"ascii\">\n",
                 field.name.c_str(), field.components);
    for (size_t n = 0; n < field.values.size(); ++n) {
      std::fprintf(f, "%.17g%c", field.values[n], n % 6 == 5 ? '\n' : ' ');
    }
    std::fprintf(f, "\n        </DataArray>\n");
  }
  std::fprintf(f,
               "      </CellData>\n"
               "      <Points>\n"
               "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
               "format=\"ascii\">\n");
  for (int64_t n = 0; n < block.PointCount(); ++n) {
    std::fprintf(f, "%.17g %.17g %.17g\n", block.x()[n], block.y()[n],
                 block.z()[n]);
  }
  std::fprintf(f,
               "        </DataArray>\n"
               "      </Points>\n"
               "    </Piece>\n"
               "  </StructuredGrid>\n"
               "</VTKFile>\n");
  return CloseChecked(std::move(file), path);
}

absl::Status WriteVtkMultiBlockIndex(const std::vector<std::string>& pieces,
                                     const std::string& path) {
  for (const std::string& piece : pieces) {
    if (!XmlSafe(piece)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "multiblock piece name \"%s\" must be non-empty [A-Za-z0-9_.-]",
          piece));
    }
  }
  ASSIGN_OR_RETURN(auto file, OpenForWriting(path, /*binary=*/false));
  std::FILE* f = file.get();
  std::fprintf(f,
               "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\">\n"
               "  <vtkMultiBlockDataSet>\n");
  for (size_t b = 0; b < pieces.size(); ++b) {
    std::fprintf(f, "    <DataSet index=\"%zu\" file=\"%s\"/>\n", b,
                 pieces[b].c_str());
  }
  std::fprintf(f,
               "  </vtkMultiBlockDataSet>\n"
               "</VTKFile>\n");
  return CloseChecked(std::move(file), path);
}

absl::StatusOr<std::vector<std::string>> WriteVtkBlocks(
    const std::vector<StructuredBlock>& blocks,
    const std::vector<std::vector<CellField>>& cell_data,
    const std::string& dir, const std::string& stem) {
  std::vector<std::string> files, pieces;
  const std::string prefix = dir.empty() ? "" : dir + "/";
  for (size_t b = 0; b < blocks.size(); ++b) {
    const std::string name = blocks.size() == 1
                                 ? stem + ".vts"
                                 : absl::StrFormat("%s_b%d.vts", stem, b);
    RETURN_IF_ERROR(
        WriteVtkStructuredGrid(blocks[b], cell_data[b], prefix + name));
    pieces.push_back(name);
    files.push_back(prefix + name);
  }
  if (blocks.size() > 1) {
    files.push_back(prefix + stem + ".vtm");
    RETURN_IF_ERROR(WriteVtkMultiBlockIndex(pieces, files.back()));
  }
  return files;
}

}  // namespace dynderiv::grid
