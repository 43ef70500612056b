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

}  // namespace dynderiv::flow::testing

#endif  // DYNDERIV_TESTS_SOLVER_FLOW_FLOW_TEST_GRIDS_H_
