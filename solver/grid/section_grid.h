#ifndef DYNDERIV_SOLVER_GRID_SECTION_GRID_H_
#define DYNDERIV_SOLVER_GRID_SECTION_GRID_H_

#include "absl/status/statusor.h"
#include "solver/geometry/section_shape.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// Lengths in geometry units. The cell counts, spacing and growth limit have
// no defaults: spec/case_defaults.cc is the one place a case default is
// written, and spec:: fills every field from the resolved case; other
// callers (tests, benchmarks) set them.
struct SectionGridOptions {
  int around = 0;  // cells around the contour (i)
  int normal = 0;  // cells from the wall outward (k)
  double wall_spacing = 0.0;
  double growth_limit = 0.0;
  // Radius of the circular far field about mid-chord; 0 = 10 chords.
  double far_field_radius = 0.0;
  int smoothing_iterations = 0;
};

// A 2-D O-grid run by the 3-D solver in the pitch plane: the section's
// (x, y) becomes the body's (x, z), one cell thick in y (y = 0 to −1, the
// unit span of Sref = c × 1) between two symmetry planes.
//
// i runs counterclockwise around the section from the trailing edge (cosine
// clustered at both edges), j is −y, k leaves the wall along its normal (the
// bisector at a sharp edge) to the far-field circle, whose points are spaced
// by the contour's arc-length fraction so that the lines do not cross.
// Patches: i_min/i_max periodic (the seam behind the trailing edge; its nodes
// coincide exactly), j_min/j_max symmetry, k_min wall, k_max far_field.
absl::StatusOr<StructuredGrid> GenerateSectionGrid(
    const geometry::SectionShape& section, const SectionGridOptions& options);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_SECTION_GRID_H_
