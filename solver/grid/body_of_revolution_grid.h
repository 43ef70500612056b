#ifndef DYNDERIV_SOLVER_GRID_BODY_OF_REVOLUTION_GRID_H_
#define DYNDERIV_SOLVER_GRID_BODY_OF_REVOLUTION_GRID_H_

#include <limits>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/geometry/body_of_revolution.h"
#include "solver/grid/normal_line_mesh.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::grid {

// Lengths in geometry units. The cell counts, spacing, growth limit and
// freestream have no defaults: spec/case_defaults.cc is the one place a case
// default is written, and spec:: fills every field from the resolved case;
// other callers (tests, benchmarks) set them.
struct BodyGridOptions {
  int axial = 0;            // cells along the body (i)
  int circumferential = 0;  // cells around it (j)
  int normal = 0;           // cells from the wall outward (k)
  bool half_body = true;    // 180° with symmetry planes, else 360° periodic
  double wall_spacing = 0.0;
  double growth_limit = 0.0;
  // Radial gap to the outer boundary in the base plane; 0 = automatic.
  double outer_gap = 0.0;
  int smoothing_iterations = 0;
  double mach = 0.0;
  double gamma = 0.0;
  double reference_length = 1.0;
  // > 0: the region behind the base to an outflow plane this far behind it
  // (geometry units) as a wake block (grid/wake_block.h); 0: the grid ends
  // at the base plane with supersonic outflow.
  double wake_length = 0.0;
  // What a finned body's fins need of the meridian mesh (left empty for a
  // plain body): a station at each x of `stations_at_x`; from
  // `radial_from_x` to the base, straight radial lines ending on the outer
  // boundary at their own x, blended in over `radial_blend` ahead of it;
  // and the pinned node at one distance from the wall on the radial lines,
  // fading out with the blend ahead of them.
  std::vector<double> stations_at_x;
  double radial_from_x = std::numeric_limits<double>::infinity();
  double radial_blend = 0.0;
  std::optional<PinnedNode> pinned;
};

// The meridian-plane mesh: i from the nose (i = 0 is the axis line ahead of
// the nose point) to the base plane, k from the wall (k = 0) to the outer
// boundary; x along the axis, the second coordinate the radius.
//
// Along the body the stations follow s = S·(ξ − ½·sin(πξ)/π), ξ = i/axial:
// twice as fine at the nose as on average (the nose carries the gradients).
// The lines leave the wall along the surface normal, except at the ends:
// the first line is the axis and the last lies in the base plane, so that
// the axis and base faces are exact; at a pointed nose and at the base the
// directions blend smoothly into those over the end tenth of the body.
absl::StatusOr<Mesh2d> BuildMeridianMesh(const geometry::BodyOfRevolution& body,
                                         const BodyGridOptions& options);

// The whole grid: the meridian mesh revolved about the x axis,
// y = r·sin φ, z = r·cos φ with φ from +z (the normal-force axis; the
// leeward side at α > 0) through +y, so (i, j, k) is right-handed. One block;
// boundary patches: i_min axis, i_max supersonic_outflow, j_min/j_max symmetry
// (half body) or periodic (the seam, whose nodes coincide exactly), k_min wall,
// k_max far_field. The circumferential angles are mirror-exact, so the grid
// is exactly symmetric about the pitch plane.
//
// INVALID_ARGUMENT for a subsonic or sonic freestream (forebody grids end at
// the base plane with supersonic outflow; a subsonic flow needs a wake grid)
// and when the wall clustering cannot fill the lines.
absl::StatusOr<StructuredGrid> GenerateBodyOfRevolutionGrid(
    const geometry::BodyOfRevolution& body, const BodyGridOptions& options);

// The arc length at which a curve that runs forward in x (a body's or an
// outer boundary's meridian) reaches station x; its end when it does not.
double ArcAtX(const geometry::BodyOfRevolution& curve, double x);

// INVALID_ARGUMENT when a count, spacing, growth limit or gamma was left
// out (the generators' first check).
absl::Status CheckBodyGridOptions(const BodyGridOptions& options);

// The meridian mesh revolved into GenerateBodyOfRevolutionGrid's block and
// patches (options.circumferential and half_body).
StructuredGrid RevolveMeridianMesh(const Mesh2d& meridian,
                                   const BodyGridOptions& options);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_BODY_OF_REVOLUTION_GRID_H_
