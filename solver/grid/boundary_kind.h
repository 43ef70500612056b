#ifndef DYNDERIV_SOLVER_GRID_BOUNDARY_KIND_H_
#define DYNDERIV_SOLVER_GRID_BOUNDARY_KIND_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::grid {

// The boundary registry: what a block face is. The case spec names them by
// the keys below; everything past the spec layer holds the enum, so an
// unknown kind is an error where it is read, never a fallback.
enum class BoundaryKind {
  kWall,               // "wall": slip wall, moving with the grid
  kFarField,           // "far_field": characteristic, moving grid
  kSupersonicInflow,   // "supersonic_inflow": freestream imposed
  kSupersonicOutflow,  // "supersonic_outflow": extrapolated
  kSymmetry,           // "symmetry": mirror plane
  kAxis,               // "axis": degenerate faces, ghosts extrapolated
  kPeriodic,           // "periodic": seam, ghosts from the opposite face
  kPressureOutlet,     // "pressure_outlet": p∞ imposed where subsonic
  // "interface": one side of a block-to-block connection. Never a spec key:
  // interfaces come from the grid (CGNS connectivity, matched Plot3D
  // faces); the solver's ghosts there are the donor block's cells.
  kInterface,
};

// The spec key of a kind ("wall", …).
const char* BoundaryKindName(BoundaryKind kind);

// INVALID_ARGUMENT (a field violation at "kind") for an unknown key.
absl::StatusOr<BoundaryKind> ParseBoundaryKind(absl::string_view key);

// "wall, far_field, …, periodic", for messages.
std::string BoundaryKindList();

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_BOUNDARY_KIND_H_
