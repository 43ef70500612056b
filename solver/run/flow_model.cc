#include "solver/run/flow_model.h"

#include "solver/flow/wall_distance.h"

namespace dynderiv::run {

void ApplyFlowModel(const spec::FlowSetup& setup, flow::MultiBlockFlow& flow) {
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
