#ifndef DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_
#define DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_

#include <memory>

#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/time/line_implicit_solver.h"
#include "solver/time/newton_krylov_solver.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// numerics.inner_solver: which PseudoTimeSolver runs the iterations.
struct InnerSolverOptions {
  enum class Method { kLineImplicit, kLuSgs, kNewtonKrylov };
  Method method = Method::kLineImplicit;
  // kLineImplicit, and kNewtonKrylov's preconditioner (newton_krylov.line
  // is ignored: `line` is used).
  LineRelaxationOptions line;
  NewtonKrylovOptions newton_krylov;  // kNewtonKrylov only
};

// REQUIRES: `residual` outlives the solver; options as each solver needs.
std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
    const InnerSolverOptions& options, flow::ResidualEvaluator& residual);

// The solver of a multi-block grid: the block-Jacobi MultiBlockSolver over
// one solver per block, or, for a single block without interfaces, that
// block's solver itself. REQUIRES: `flow` outlives the solver; its flow
// model set.
std::unique_ptr<PseudoTimeSolver> MakePseudoTimeSolver(
    const InnerSolverOptions& options, flow::MultiBlockFlow& flow);

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_SOLVER_REGISTRY_H_
