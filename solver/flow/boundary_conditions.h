#ifndef DYNDERIV_SOLVER_FLOW_BOUNDARY_CONDITIONS_H_
#define DYNDERIV_SOLVER_FLOW_BOUNDARY_CONDITIONS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/flow_block.h"
#include "solver/flow/ideal_gas.h"

namespace dynderiv::flow {

// One cell row normal to a boundary face: the face, and the cells at depth
// 0 and 1 inside and outside (ghosts), as FlowBlock::Cell indices. In a
// direction one cell thick, depth 1 inside is the same cell as depth 0.
struct BoundaryRow {
  int d = 0;
  int64_t face = 0;
  // +1 when the stored face normal points out of the block (max faces).
  double outward = 1.0;
  int64_t inside[2] = {0, 0};
  int64_t ghost[2] = {0, 0};
  // The cells at the opposite end of the block (periodic partner):
  // opposite[0] is the one the first ghost copies.
  int64_t opposite[2] = {0, 0};
  // Distances of inside[0], inside[1] centres from the face plane.
  double depth[2] = {0.0, 0.0};
};

// What a wall patch imposes beyond impermeability. Euler walls slip; a
// viscous model makes them no-slip: the ghost velocity 2·v_w − v mirrors
// the inside one through the wall's velocity v_w (the grid's, plus the
// surface's own), and the ghost temperature keeps the inside one
// (adiabatic) or mirrors it through θ_w (isothermal), so the face
// averages are the wall's values.
struct WallCondition {
  bool no_slip = false;
  // θ_w = p/ρ of an isothermal wall; 0: adiabatic.
  double theta = 0.0;
  // The velocity of the wall's surface relative to its grid, reference
  // axes, tangential to the wall (a belt, a wall sliding along itself):
  // rotated with the grid and added to its velocity.
  Eigen::Vector3d surface_velocity = Eigen::Vector3d::Zero();
};

// All rows of a patch, in the order the loads and tests see them.
std::vector<BoundaryRow> BoundaryRows(const FlowBlock& block,
                                      const grid::BoundaryPatch& patch);

// The two ghost states of one boundary row of a patch of `kind`, from the
// conservative states inside (i0, i1) and, for a periodic patch, at the
// opposite end (o0, o1). The first ghost depends on i0 (or o0) alone, which
// is what the implicit operator linearizes. `wall` applies to kWall only.
void GhostStates(const FlowBlock& block, const IdealGas& gas,
                 const Primitive& freestream, grid::BoundaryKind kind,
                 const BoundaryRow& row, const double* i0, const double* i1,
                 const double* o0, const double* o1, double* g0, double* g1,
                 const WallCondition& wall = {});

// Fills the ghost layers of every patch of `block` in `u` (conservative,
// FlowBlock::Cell indexing). Walls and symmetry planes mirror the velocity
// relative to the moving face; the wall ghost pressure carries the normal
// momentum balance with the wall's acceleration, ∂p/∂n = −ρ·a_wall·n
// (the curvature term ρu_t²/R is left out, as usual for slip walls).
// The far field uses the Riemann invariants Θ ± 2a/(γ−1) of the motion
// relative to the face, with entropy and tangential velocity taken from
// upstream. `walls`, when given, holds the condition of every patch (read
// for the walls); none: slip walls.
void ApplyBoundaryConditions(const FlowBlock& block, const IdealGas& gas,
                             const Primitive& freestream,
                             const std::vector<grid::BoundaryKind>& kinds,
                             const std::vector<std::vector<BoundaryRow>>& rows,
                             std::vector<double>& u,
                             const std::vector<WallCondition>* walls = nullptr);

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_BOUNDARY_CONDITIONS_H_
