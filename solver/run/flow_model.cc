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
  if (flow.size() == 1) {
    ApplyFlowModel(setup, flow.residual(0));
    return;
  }
  if (!setup.viscous) return;
  std::vector<const flow::FlowBlock*> blocks;
  for (int b = 0; b < flow.size(); ++b) blocks.push_back(&flow.block(b));
  for (int b = 0; b < flow.size(); ++b) {
    flow::ResidualEvaluator& residual = flow.residual(b);
    residual.SetViscous(*setup.viscous);
    if (setup.turbulent) {
      residual.SetTurbulence(flow::WallDistance(flow.grid(), blocks, b));
    }
  }
}

}  // namespace dynderiv::run
