#include "solver/grid/flat_plate_grid.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/grid/wall_clustering.h"
#include "solver/status/status_macros.h"

namespace dynderiv::grid {
int FlatPlateUpstreamCells(const FlatPlateGridOptions& o) {
  return std::max(2, CellsToReach(o.upstream_length, o.leading_edge_spacing,
                                  o.growth_limit));
}

absl::StatusOr<StructuredGrid> GenerateFlatPlateGrid(
    const FlatPlateGridOptions& o) {
  if (!(o.length > 0.0) || !(o.upstream_length > 0.0) || !(o.height > 0.0) ||
      !(o.leading_edge_spacing > 0.0) || o.along < 2 || o.normal < 2 ||
      !(o.wall_spacing > 0.0) || !(o.growth_limit > 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "flat plate grid options: length %g, upstream_length %g, height %g, "
        "leading_edge_spacing %g (each > 0), along %d, normal %d (>= 2), "
        "wall_spacing %g (> 0), growth_limit %g (> 1)",
        o.length, o.upstream_length, o.height, o.leading_edge_spacing, o.along,
        o.normal, o.wall_spacing, o.growth_limit));
  }
  // The streamwise line is checked here, where its fields can be named:
  // GeometricDistribution's own messages speak of the normal direction.
  const double h = o.leading_edge_spacing;
  if (h * o.along >= o.length) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "geometry.flat_plate.leading_edge_spacing: %g plate lengths is too "
        "large for grid.axial = %d cells along the plate (uniform spacing "
        "would be %g)",
        h / o.length, o.along, 1.0 / o.along));
  }
  if (CellsToReach(o.length, h, o.growth_limit) > o.along) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "grid.axial = %d cells cannot span the plate from a leading-edge "
        "spacing of %g plate lengths with growth <= grid.growth_limit = %g; "
        "use grid.axial >= %d, or a larger "
        "geometry.flat_plate.leading_edge_spacing or grid.growth_limit",
        o.along, h / o.length, o.growth_limit,
        CellsToReach(o.length, h, o.growth_limit)));
  }
  const int upstream = FlatPlateUpstreamCells(o);
  ASSIGN_OR_RETURN(auto plate, GeometricDistribution(
                                   o.length, {o.along, h, o.growth_limit}));
  ASSIGN_OR_RETURN(
      auto ahead,
      GeometricDistribution(o.upstream_length, {upstream, h, o.growth_limit}));
  ASSIGN_OR_RETURN(auto up,
                   GeometricDistribution(
                       o.height, {o.normal, o.wall_spacing, o.growth_limit}));
  std::vector<double> x;
  for (int n = upstream; n > 0; --n) x.push_back(-ahead[n]);
  x.insert(x.end(), plate.begin(), plate.end());

  StructuredGrid grid;
  grid.blocks.emplace_back(int(x.size()), 2, o.normal + 1);
  StructuredBlock& block = grid.blocks.back();
  for (int k = 0; k <= o.normal; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < int(x.size()); ++i) {
        block.SetPoint(i, j, k, {x[i], j - 1.0, up[k]});
      }
    }
  }
  BoundaryPatch symmetry_ahead{0, BlockFace::kKMin, BoundaryKind::kSymmetry};
  symmetry_ahead.end = {upstream, -1};
  BoundaryPatch plate_wall{0, BlockFace::kKMin, BoundaryKind::kWall};
  plate_wall.begin = {upstream, 0};
  grid.patches = {{0, BlockFace::kIMin, BoundaryKind::kFarField},
                  {0, BlockFace::kIMax, BoundaryKind::kPressureOutlet},
                  {0, BlockFace::kJMin, BoundaryKind::kSymmetry},
                  {0, BlockFace::kJMax, BoundaryKind::kSymmetry},
                  symmetry_ahead,
                  plate_wall,
                  {0, BlockFace::kKMax, BoundaryKind::kFarField}};
  return grid;
}

}  // namespace dynderiv::grid
