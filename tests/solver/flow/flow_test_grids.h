#ifndef DYNDERIV_TESTS_SOLVER_FLOW_FLOW_TEST_GRIDS_H_
#define DYNDERIV_TESTS_SOLVER_FLOW_FLOW_TEST_GRIDS_H_

#include <vector>

#include "solver/grid/structured_block.h"

namespace dynderiv::flow::testing {

// The unit-ish box [0, 1.2] × [0, 1] × [0, 0.8] with a smooth interior
// distortion (faces non-planar, cells skewed), right-handed.
grid::StructuredBlock DistortedBox(int ci, int cj, int ck);

// Boundary types that admit a uniform flow: supersonic inflow and outflow
// in i, periodic in j, far field in k.
std::vector<grid::BoundaryPatch> OpenBoxPatches();

// DistortedBox(ci, cj, ck) as a grid: supersonic inflow and outflow in i,
// periodic in j, the k_min face a wall for its first 5 cells in i and a
// symmetry plane beyond (two patches of one face), far field at k_max.
grid::StructuredGrid PatchedBox(int ci, int cj, int ck);

// A 2-D compression ramp of angle `ramp_deg` starting at x = 0, in a
// channel x ∈ [−0.5, 1.5], y from the wall to 1.6; one cell in z (j) with
// symmetry planes. Patches: supersonic inflow / outflow in i, symmetry in
// j, wall at k_min, far field at k_max.
grid::StructuredGrid Ramp(int ci, int ck, double ramp_deg);

// The square [−5, 5]² in x (i) and y (k), n × n cells, periodic in both,
// one cell in z (j, towards −z) between symmetry planes.
grid::StructuredGrid PeriodicSquare(int n);

// A channel 0 ≤ y ≤ height (k, wall patches at both ends) periodic over
// 0.5 in x (i, 4 cells), one cell deep in z (j, towards −z, symmetry
// planes); the spacing in y grows geometrically by `growth` from y = 0.
// Patches in the order i_min, i_max, j_min, j_max, k_min, k_max.
grid::StructuredGrid WallChannel(int nk, double height, double growth);

}  // namespace dynderiv::flow::testing

#endif  // DYNDERIV_TESTS_SOLVER_FLOW_FLOW_TEST_GRIDS_H_
