#ifndef DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_
#define DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_

#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/spec/flow_setup.h"

namespace dynderiv::run {

// Makes `residual` solve the case's flow.model: nothing for Euler, the
// viscous fluxes and no-slip walls for LAMINAR, and for RANS_SA the
// Spalart–Allmaras model too, with the exact wall distance of the case's
// grid (its first block, the one `residual` was built on). Before the
// pseudo-time solver is made: the registry wraps a RANS flow's solver in the
// segregated turbulence solver.
void ApplyFlowModel(const spec::FlowSetup& setup,
                    flow::ResidualEvaluator& residual);
// Every block's, the wall distance to the walls of every block.
void ApplyFlowModel(const spec::FlowSetup& setup, flow::MultiBlockFlow& flow);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_FLOW_MODEL_H_
