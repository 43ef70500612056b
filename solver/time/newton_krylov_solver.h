#ifndef DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_

#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/residual.h"
#include "solver/time/fgmres.h"
#include "solver/time/line_implicit_solver.h"
#include "solver/time/line_relaxation.h"
#include "solver/time/pseudo_time_solver.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

// numerics.krylov_dimension, cfl_growth and cfl_max with the line
// preconditioner's options. No defaults (spec/case_defaults.cc).
// REQUIRES: krylov_dimension >= 1; cfl_growth >= 0; cfl_max > 0;
// 0 < linear_tolerance < 1; line as LineRelaxationOptions.
struct NewtonKrylovOptions {
  int krylov_dimension = 0;
  // Switched evolution relaxation (Mulder & van Leer, J. Comput. Phys.
  // 59, 1985): CFL = cfl·(R₁/R)^cfl_growth, R₁ the first residual of the
  // physical step (or of the steady solve), halved for each iteration of
  // the step whose residual rose, capped at cfl_max and never below a
  // tenth of cfl.
  double cfl_growth = 0.0;
  double cfl_max = 0.0;
  // The Newton iteration's linear solve stops at this fraction of the
  // residual (an inexact Newton method).
  double linear_tolerance = 0.0;
  LineRelaxationOptions line;
};

// Jacobian-free Newton–Krylov (Knoll & Keyes, J. Comput. Phys. 193, 2004)
// in pseudo time: each iteration solves
//   [V/Δτ·I + ∂R*/∂U]·ΔU = −R*(U)
// by FGMRES, where ∂R*/∂U·v is the difference quotient of the full
// second-order residual — limiter, boundary conditions and the BDF2 term
// included — and the preconditioner is the line relaxation of the
// first-order operator (line_relaxation.h). The CFL grows as the residual
// falls (SER), so the iteration tends to Newton's method on R* = 0. The
// Krylov vectors are scaled by 1/V, so the linear solve is judged in the
// norm the residual is reported in.
//
// Deterministic: the dot products are summed in fixed chunks, the
// relaxation is thread-independent, so results do not depend on the
// number of threads.
class NewtonKrylovSolver : public PseudoTimeSolver {
 public:
  // REQUIRES: `residual` outlives this; options as documented.
  NewtonKrylovSolver(flow::ResidualEvaluator& residual,
                     const NewtonKrylovOptions& options);

  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  void BeginStep() override {
    since_refresh_ = -1;
    first_residual_ = 0.0;
  }
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override {
    return EvaluateDualTimeResidual(residual_, physical, u, r_);
  }
  const std::vector<double>& residual() const override { return r_; }

  // The CFL of the last iteration, after the growth.
  double last_cfl() const { return last_cfl_; }
  // Bytes held: the preconditioner, the Krylov vectors and the scratch.
  size_t MemoryBytes() const;

 private:
  // Interior (compact, 5 per cell in i-j-k order) from stored and back.
  void Gather(const std::vector<double>& stored, std::vector<double>& compact,
              bool per_volume) const;
  void Scatter(const std::vector<double>& compact, std::vector<double>& stored,
               bool times_volume) const;
  void ApplyJacobian(const std::vector<double>& v, std::vector<double>& out);

  flow::ResidualEvaluator& residual_;
  const flow::FlowBlock& block_;
  NewtonKrylovOptions options_;
  LineRelaxation relaxation_;
  Fgmres fgmres_;
  std::vector<int64_t> stored_of_;  // stored cell of each compact cell
  std::vector<double> volume_;      // of each compact cell
  std::vector<double> diagonal_;    // V/Δτ = Σλ/CFL of each compact cell
  // State and residual of the Newton iteration, the perturbed ones, and
  // stored-layout scratch for the maps.
  std::vector<double> r_, u0_, u_perturbed_, r_perturbed_, stored_in_,
      stored_out_;
  std::vector<double> b_, x_;  // compact
  const std::vector<double>* u_ = nullptr;
  const PhysicalTimeTerms* physical_ = nullptr;
  double u_rms_ = 1.0;
  double first_residual_ = 0.0;
  double last_residual_ = 0.0;
  double cfl_penalty_ = 1.0;  // halved each time the residual rises
  double last_cfl_ = 0.0;
  int since_refresh_ = -1;
  double factored_cfl_ = 0.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_
