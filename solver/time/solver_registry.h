#ifndef DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_
#define DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_

#include <memory>

#include "solver/flow/residual.h"
#include "solver/time/line_implicit_solver.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// numerics.inner_solver: which PseudoTimeSolver runs the iterations.
struct InnerSolverOptions {
  enum class Method { kLineImplicit, kLuSgs };
  Method method = Method::kLineImplicit;
  LineRelaxationOptions line;  // kLineImplicit only
};

// REQUIRES: `residual` outlives the solver; options as each solver needs.
std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
    const InnerSolverOptions& options, flow::ResidualEvaluator& residual);

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_
