#ifndef DYNDERIV_SOLVER_GRID_WALL_CLUSTERING_H_
#define DYNDERIV_SOLVER_GRID_WALL_CLUSTERING_H_

#include <vector>

#include "absl/status/statusor.h"

namespace dynderiv::grid {

// Wall-normal point distribution: `cells` intervals whose first has exactly
// `first_spacing` and which then grow geometrically, at one ratio q, to end
// exactly at `length`. q is bounded by `growth_limit`.
struct WallClustering {
  int cells = 0;
  double first_spacing = 0.0;
  double growth_limit = 0.0;  // REQUIRES: > 1
};

// Distances from the wall of the cells + 1 points, 0 first, `length` last.
// INVALID_ARGUMENT naming grid.normal / grid.wall_spacing / grid.growth_limit
// when the line cannot be filled: the first spacing is too large for the
// length, or q would exceed the limit (the message gives the number of cells
// that would do).
absl::StatusOr<std::vector<double>> GeometricDistribution(
    double length, const WallClustering& clustering);

// The fewest cells growing from `first_spacing` at ratio `growth` (> 1)
// that reach `length`.
int CellsToReach(double length, double first_spacing, double growth);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_WALL_CLUSTERING_H_
