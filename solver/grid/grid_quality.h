#ifndef DYNDERIV_SOLVER_GRID_GRID_QUALITY_H_
#define DYNDERIV_SOLVER_GRID_GRID_QUALITY_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// What an engineer checks before running on a grid.
//
// Per cell, the extent along index direction d is h_d = V / |S̄_d| with S̄_d
// the mean of the cell's two d-faces (well defined at a degenerate axis
// face). Aspect ratio = max h / min h over the directions with more than one
// cell (a one-cell-thick 2-D grid's span does not count). Growth ratio = the
// largest ratio of h_d between neighbours along d (>= 1). Orthogonality at a
// face = 90° minus the angle between its normal and the line joining the
// centres on either side (a cell centre and the face centre on a boundary): 90°
// is orthogonal.
struct GridQuality {
  int64_t cells = 0;
  double total_volume = 0.0;
  double min_volume = 0.0;
  double max_volume = 0.0;
  int64_t non_positive_volumes = 0;
  // Block and (i, j, k) of the smallest volume.
  int min_volume_block = 0;
  std::array<int, 3> min_volume_cell = {0, 0, 0};
  double max_aspect_ratio = 0.0;
  double max_growth_ratio = 0.0;
  double min_orthogonality_deg = 90.0;
  // Largest |Σ outward S| / Σ|S| over the cells.
  double max_closure_error = 0.0;
  // Faces with exactly zero area (the axis).
  int64_t degenerate_faces = 0;
};

GridQuality AssessQuality(const StructuredGrid& grid,
                          const std::vector<BlockMetrics>& metrics);

// FAILED_PRECONDITION naming the block and cell when any volume is <= 0.
absl::Status CheckPositiveVolumes(const GridQuality& quality);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_GRID_QUALITY_H_
