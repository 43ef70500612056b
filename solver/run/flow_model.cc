#include "solver/run/flow_model.h"

#include "solver/flow/wall_distance.h"

namespace dynderiv::run {

void ApplyFlowModel(const spec::FlowSetup& setup,
                    flow::ResidualEvaluator& residual) {
  if (!setup.viscous) return;
  residual.SetViscous(*setup.viscous);
  if (setup.turbulent) {
    residual.SetTurbulence(
        flow::WallDistance(setup.grid.grid.blocks[0], residual.block()));
  }
}

void ApplyFlowModel(const spec::FlowSetup& setup, flow::MultiBlockFlow& flow) {
  for (int b = 0; b < flow.size(); ++b) ApplyFlowModel(setup, flow.residual(b));
}

}  // namespace dynderiv::run
