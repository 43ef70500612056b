#ifndef DYNDERIV_SOLVER_GRID_VTK_WRITER_H_
#define DYNDERIV_SOLVER_GRID_VTK_WRITER_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// A cell-centred field to show in ParaView: `components` values per cell
// (1 = scalar, 3 = vector), cells in the block's i-fastest order.
struct CellField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// Writes one VTK XML structured grid (.vts, ASCII data, Float64) with the
// given cell data. INVALID_ARGUMENT when a field's size does not match the
// block's cells; the name must be XML-safe ([A-Za-z0-9_.-]).
absl::Status WriteVtkStructuredGrid(const StructuredBlock& block,
                                    const std::vector<CellField>& cell_data,
                                    const std::string& path);

// Writes a .vtm multiblock index referring to the given .vts files (by
// their names relative to the index).
absl::Status WriteVtkMultiBlockIndex(const std::vector<std::string>& pieces,
                                     const std::string& path);

// The blocks of a grid in `dir`: `stem`.vts for a single block; for
// several, `stem`_b0.vts, `stem`_b1.vts, … and the index `stem`.vtm.
// cell_data[b] is block b's. Returns the paths written, the file to open
// last.
absl::StatusOr<std::vector<std::string>> WriteVtkBlocks(
    const std::vector<StructuredBlock>& blocks,
    const std::vector<std::vector<CellField>>& cell_data,
    const std::string& dir, const std::string& stem);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_VTK_WRITER_H_
