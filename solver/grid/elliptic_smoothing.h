#ifndef DYNDERIV_SOLVER_GRID_ELLIPTIC_SMOOTHING_H_
#define DYNDERIV_SOLVER_GRID_ELLIPTIC_SMOOTHING_H_

#include "absl/status/status.h"
#include "solver/grid/normal_line_mesh.h"
#include "solver/grid/wall_clustering.h"

namespace dynderiv::grid {

// Elliptic smoothing of an algebraic 2-D mesh that keeps its wall clustering.
//
// Winslow's equations α·x_ξξ − 2β·x_ξη + γ·x_ηη = 0 (Winslow, J. Comput.
// Phys. 1, 1967; Thompson, Warsi & Mastin, "Numerical Grid Generation",
// 1985, ch. 6) are relaxed by Gauss–Seidel sweeps on a copy of the mesh with
// uniform spacing along each k-line, where they need no control functions;
// every smoothed k-line is then re-populated by arc length (spline through
// its points) with the geometric wall clustering, so the first spacing and
// the growth limit still hold. Boundary points stay where they are; with
// `periodic_i` the first and last i-lines are one seam and move together.
//
// REQUIRES: mesh->ni >= 3, mesh->nk == clustering.cells + 1.
absl::Status SmoothMesh(int sweeps, const WallClustering& clustering,
                        bool periodic_i, Mesh2d* mesh);

}  // namespace dynderiv::grid

#endif  // DYNDERIV_SOLVER_GRID_ELLIPTIC_SMOOTHING_H_
