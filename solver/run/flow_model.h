#ifndef DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_
#define DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_

#include "solver/flow/multi_block_flow.h"
#include "solver/spec/flow_setup.h"

namespace dynderiv::run {

// Makes every block of `flow` solve the case's flow.model: nothing for
// Euler, the viscous fluxes and no-slip walls for LAMINAR, and for RANS_SA
// the Spalart–Allmaras model too, with the exact distance to the walls of
// every block. Before the pseudo-time solver is made: the registry wraps a
// RANS flow's solver in the segregated turbulence solver.
void ApplyFlowModel(const spec::FlowSetup& setup, flow::MultiBlockFlow& flow);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_
