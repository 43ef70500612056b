#include "solver/time/solver_registry.h"

#include "solver/time/lu_sgs.h"

namespace dynderiv::time {

std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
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

}  // namespace dynderiv::time
