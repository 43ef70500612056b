#ifndef DYNDERIV_SOLVER_GRID_OUTER_BOUNDARY_H_
#define DYNDERIV_SOLVER_GRID_OUTER_BOUNDARY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "solver/geometry/body_of_revolution.h"

namespace dynderiv::grid {

// Engineering estimate of the shock a body of revolution carries in
// supersonic flow, used only to size the grid's outer boundary.
//
// Pointed nose: a conical shock from the tip at the angle σ of the
// small-disturbance cone rule sin²σ = (γ+1)/2·sin²δ + 1/M² (δ the flank
// angle; Rasmussen, "Hypersonic Flow", 1994, §6). Blunt nose: Billig's
// hyperbola (Billig, J. Spacecraft Rockets 4(6), 1967) with standoff
// Δ = 0.143·Rn·exp(3.24/M²), vertex radius Rc = 1.143·Rn·exp(0.54/(M−1)^1.2)
// and asymptotic angle σ.
struct ShockEstimate {
  double angle = 0.0;          // σ, radians
  double x_vertex = 0.0;       // nose x − standoff
  double vertex_radius = 0.0;  // Rc; 0 for a conical shock
  // Radius of the shock surface at axial station x (0 ahead of the vertex).
  double RadiusAt(double x) const;
};

ShockEstimate EstimateShock(const geometry::BodyOfRevolution& body, double mach,
                            double gamma);

struct OuterBoundaryRequest {
  double mach = 0.0;
  double gamma = 0.0;
  double reference_length = 1.0;
  // Radial gap between the body's shoulder and the outer boundary in the
  // base plane, geometry units; 0 = choose one.
  double base_gap = 0.0;
  // The outer boundary stays at least this far ahead of the nose (room for
  // the wall-normal cells of the axis line).
  double min_front_gap = 0.0;
};

// The outer boundary of a forebody grid: a sphere-cone from a point ahead of
// the nose to the base plane that encloses the estimated shock with a 20 %
// radial margin everywhere. With base_gap = 0 the smallest such boundary (and
// at least half a reference length from the shoulder) is chosen; a given
// base_gap that cuts the estimated shock is an INVALID_ARGUMENT naming
// grid.outer_distance and the distance that would do.
absl::StatusOr<std::unique_ptr<geometry::BodyOfRevolution>> MakeOuterBoundary(
    const geometry::BodyOfRevolution& body,
    const OuterBoundaryRequest& request);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_OUTER_BOUNDARY_H_
