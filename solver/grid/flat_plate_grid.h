#ifndef DYNDERIV_SOLVER_GRID_FLAT_PLATE_GRID_H_
#define DYNDERIV_SOLVER_GRID_FLAT_PLATE_GRID_H_

#include "absl/status/statusor.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// Lengths in geometry units. No defaults: spec/case_defaults.cc fills them
// from the resolved case; other callers (tests) set every field.
struct FlatPlateGridOptions {
  double length = 0.0;                // the plate, from x = 0
  double upstream_length = 0.0;       // the inflow region ahead of it
  double height = 0.0;                // of the domain above the plate
  double leading_edge_spacing = 0.0;  // streamwise, at x = 0
  int along = 0;                      // cells along the plate (i)
  int normal = 0;                     // cells from the plate up (k)
  double wall_spacing = 0.0;          // first cell height
  double growth_limit = 0.0;  // of neighbouring spacings, both directions
};

// An H-grid of the upper side of a zero-thickness plate on z = 0, run by
// the 3-D solver as one cell in y (y = −1 to 0, the unit span of
// Sref = L × 1, as a section's): i along +x, j along +y, k along +z
// (right-handed). The streamwise spacing grows geometrically away from the
// leading edge both ways: `along` cells to the trailing edge, and ahead of
// it the fewest cells that reach x = −upstream_length within the growth
// limit. The wall-normal spacing grows from `wall_spacing` to `height`.
// Patches: i_min far_field, i_max pressure_outlet (the boundary layer
// leaves through it), j_min/j_max symmetry, k_min symmetry ahead of the
// leading edge and wall along the plate, k_max far_field.
//
// INVALID_ARGUMENT naming the option (with its spec path) when the cells
// cannot span the plate or the height within the growth limit.
absl::StatusOr<StructuredGrid> GenerateFlatPlateGrid(
    const FlatPlateGridOptions& options);

// The number of cells ahead of the leading edge GenerateFlatPlateGrid
// puts there (the plate's wall patch starts at that i).
int FlatPlateUpstreamCells(const FlatPlateGridOptions& options);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_FLAT_PLATE_GRID_H_
