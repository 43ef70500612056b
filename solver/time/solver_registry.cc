#include "solver/time/solver_registry.h"

#include "solver/time/lu_sgs.h"
#include "solver/time/multi_block_solver.h"
#include "solver/time/segregated_turbulence.h"

namespace dynderiv::time {

namespace {

std::unique_ptr<PseudoTimeSolver> MakeFlowSolver(
    const InnerSolverOptions& options, flow::ResidualEvaluator& residual) {
  switch (options.method) {
    case InnerSolverOptions::Method::kLuSgs:
      return std::make_unique<LuSgsSolver>(residual);
    case InnerSolverOptions::Method::kNewtonKrylov: {
      NewtonKrylovOptions nk = options.newton_krylov;
      nk.line = options.line;
      return std::make_unique<NewtonKrylovSolver>(residual, nk);
    }
    case InnerSolverOptions::Method::kLineImplicit:
      break;
  }
  return std::make_unique<LineImplicitSolver>(residual, options.line);
}

}  // namespace

std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
    const InnerSolverOptions& options, flow::ResidualEvaluator& residual) {
  auto flow = MakeFlowSolver(options, residual);
  if (residual.turbulence() == nullptr) return flow;
  return std::make_unique<SegregatedTurbulenceSolver>(std::move(flow), residual,
                                                      options.line.plane_order);
}

std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
    const InnerSolverOptions& options, flow::MultiBlockFlow& flow) {
  if (flow.size() == 1 && flow.exchange().size() == 0) {
    return MakePseudoTimeSolver(options, flow.residual(0));
  }
  std::vector<std::unique_ptr<PseudoTimeSolver>> blocks;
  for (int b = 0; b < flow.size(); ++b) {
    blocks.push_back(MakePseudoTimeSolver(options, flow.residual(b)));
  }
  return std::make_unique<MultiBlockSolver>(flow, std::move(blocks));
}

}  // namespace dynderiv::time
