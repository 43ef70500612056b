#ifndef DYNDERIV_SOLVER_GRID_PLOT3D_H_
#define DYNDERIV_SOLVER_GRID_PLOT3D_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"

// Plot3D grid files, the multi-block "whole" format without iblanking:
//
//   nblocks
//   ni_1 nj_1 nk_1  ni_2 nj_2 nk_2 ...
//   block 1: x(i,j,k) for all points (i fastest, then j, then k), then all y,
//            then all z; block 2: ...
//
// ASCII: whitespace-separated, coordinates printed with 17 significant
// digits, so a write → read round trip is bit-exact.
// Binary: Fortran unformatted sequential records (4-byte length markers
// before and after each record), little-endian, 32-bit integers and 64-bit
// doubles — one record for nblocks, one for all the dimensions, one per block
// for its coordinates. ParaView reads it with "Binary File", "Multi Grid",
// "Has Byte Count", "Double Precision" and "3D" set, "I Blanking" unset.
namespace dynderiv::grid {

enum class Plot3dFormat { kAscii, kBinary };

absl::Status WritePlot3d(const std::vector<StructuredBlock>& blocks,
                         const std::string& path, Plot3dFormat format);

// Reads either format (told apart by the first bytes). Any file that is not
// a consistent grid — truncated, trailing data, bad record markers, single
// precision, iblanked, dimensions < 2, non-finite coordinates, more than
// `max_points` points in all — is an INVALID_ARGUMENT naming the file and
// what is wrong with it; an unreadable file is NOT_FOUND.
absl::StatusOr<std::vector<StructuredBlock>> ReadPlot3d(const std::string& path,
                                                        int64_t max_points);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_PLOT3D_H_
