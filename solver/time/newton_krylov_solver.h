#ifndef DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_

#include <cmath>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/residual.h"
#include "solver/time/cfl_penalty.h"
#include "solver/time/fgmres.h"
#include "solver/time/line_implicit_solver.h"
#include "solver/time/line_relaxation.h"
#include "solver/time/lu_sgs.h"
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
  // residual (an inexact Newton method). Where the residual has not halved
  // in kStallWindow Newton iterations, the solve tightens tenfold,
  // down to kTightestTolerance, for the rest of the step (steady: of the
  // solve): a tolerance on the global norm can be met while a few cells
  // are left as they were (docs/inner_solver.md).
  // REQUIRES: linear_tolerance >= kTightestTolerance.
  double linear_tolerance = 0.0;
  static constexpr int kStallWindow = 20;
  static constexpr double kTightestTolerance = 1e-3;
  static constexpr double kStartCfl = 5.0;
  static constexpr int kQuietIterations = 10;
  // numerics.newton_switch: each physical step (and a steady solve) runs
  // line-implicit iterations while at their rate over the last three they
  // would reach the goal (SetGoal) in the iterations left, and while they
  // reduce the residual by at least this factor per iteration or are
  // within one Newton iteration's cost of the goal, then Newton–Krylov;
  // should two Newton iterations running be slower than the line
  // iterations' mean rate over the step, line iterations finish it. 0 runs
  // Newton–Krylov from the first iteration, with no way back.
  // REQUIRES: 0 <= newton_switch < 1.
  double newton_switch = 0.0;
  LineRelaxationOptions line;
};

// Where Newton runs from the first iteration (newton_switch 0, the RANS
// default), a steady solve begins with scalar LU-SGS (lu_sgs.h, no update
// limit) at a CFL of at most kStartCfl, until it has run kQuietIterations
// at that CFL without changing any cell's density or pressure by more than
// the update limit (the shocks have formed and stand), or for half the
// solve's iterations. From a uniform start Newton's steps are held by the
// update limit where a shock must travel: on the blunt cone's y⁺ 1 nose
// RANS Newton lost positivity within 230–330 iterations; with the start it
// converged on two grids at α 5° (not yet with the body pitched 5° for a
// free vibration, where ν̃'s residual wanders: docs/viscous_flow.md), and
// the other RANS cases measured converge as before in less time, LU-SGS's
// iterations being cheap. Where line iterations come first
// they take the start (the laminar plates, started so, stalled below 4.5
// of 5 orders in 400 iterations; docs/inner_solver.md).
//
// Jacobian-free Newton–Krylov (Knoll & Keyes, J. Comput. Phys. 193, 2004)
// in pseudo time, after line-implicit iterations while those converge well
// (SU2's Newton–Krylov also starts from its approximate-Jacobian iterations:
// far from the solution they are cheaper and as good). Each Newton
// iteration solves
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
    line_.BeginStep();
    since_refresh_ = -1;
    first_residual_ = 0.0;
    newton_ = options_.newton_switch <= 0.0;
    recent_.clear();
    target_residual_ = 0.0;
    line_rate_ = 0.0;
    newton_iterations_ = 0;
    slow_newton_ = 0;
    reverted_ = false;
    linear_tolerance_ = options_.linear_tolerance;
    stall_mark_ = INFINITY;
    since_mark_ = 0;
  }
  // The switch also comes when the line-implicit iterations, at their rate
  // over the last three, would not reach the target in the iterations left.
  void SetGoal(double target_residual, int iterations_left) override {
    target_residual_ = target_residual;
    iterations_left_ = iterations_left;
  }
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override {
    if (start_) return start_->ResidualNorm(u, physical);
    if (!newton_) return line_.ResidualNorm(u, physical);
    return EvaluateDualTimeResidual(residual_, physical, u, r_);
  }
  const std::vector<double>& residual() const override {
    if (start_) return start_->residual();
    return newton_ ? r_ : line_.residual();
  }

  // The CFL of the last iteration, after the growth.
  double last_cfl() const override { return last_cfl_; }
  // Whether the last iteration was a Newton iteration (not a line-implicit
  // or a steady start's one).
  bool last_was_newton() const { return last_was_newton_; }
  // Whether the last iteration was the steady start's LU-SGS.
  bool last_was_start() const { return last_was_start_; }
  // The linear tolerance the next Newton iteration solves to.
  double linear_tolerance() const { return linear_tolerance_; }
  // Bytes held: the preconditioner, the Krylov vectors and the scratch.
  size_t MemoryBytes() const;

 private:
  // Interior (compact, 5 per cell in i-j-k order) from stored and back.
  void Gather(const std::vector<double>& stored, std::vector<double>& compact,
              bool per_volume) const;
  void Scatter(const std::vector<double>& compact, std::vector<double>& stored,
               bool times_volume) const;
  void ApplyJacobian(const std::vector<double>& v, std::vector<double>& out);
  // An iteration of the steady start's LU-SGS.
  absl::StatusOr<IterationReport> StartIterate(std::vector<double>& u,
                                               double cfl);
  // The rest of the step (of a steady solve: the rest of it) in line
  // iterations.
  void RevertToLineIterations();
  // `residual`: R*(u), just evaluated into r_.
  absl::StatusOr<IterationReport> NewtonIterate(
      std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical,
      double residual);

  flow::ResidualEvaluator& residual_;
  const flow::FlowBlock& block_;
  NewtonKrylovOptions options_;
  // The iterations before the switch, and its relaxation the
  // preconditioner after it.
  LineImplicitSolver line_;
  Fgmres fgmres_;
  std::vector<int64_t> stored_of_;  // stored cell of each compact cell
  std::vector<double> volume_;      // of each compact cell
  std::vector<double> diagonal_;    // V/Δτ = Σλ/CFL of each compact cell
  // State and residual of the Newton iteration, the perturbed ones, and
  // stored-layout scratch for the maps.
  std::vector<double> r_, u_perturbed_, r_perturbed_, stored_in_, stored_out_;
  std::vector<double> b_, x_;  // compact
  const std::vector<double>* u_ = nullptr;
  const PhysicalTimeTerms* physical_ = nullptr;
  double u_rms_ = 1.0;
  double first_residual_ = 0.0;
  double last_residual_ = 0.0;
  CflPenalty cfl_penalty_;
  double last_cfl_ = 0.0;
  int since_refresh_ = -1;
  double factored_cfl_ = 0.0;
  bool newton_ = false;  // this step has switched to Newton
  bool last_was_newton_ = false;
  bool last_was_start_ = false;
  std::vector<double> recent_;    // the step's line-implicit residuals
  double target_residual_ = 0.0;  // 0: no goal told
  int iterations_left_ = 0;
  // The line iterations' rate per iteration when the step switched (0:
  // Newton from the start, nothing to fall back to), the step's Newton
  // iterations, how many running were slower than that rate, and whether
  // the step went back to line iterations for good.
  double line_rate_ = 0.0;
  int newton_iterations_ = 0;
  int slow_newton_ = 0;
  bool reverted_ = false;
  // This step's linear tolerance, the stall test's mark (the first Newton
  // residual below half the mark before it) and the Newton iterations
  // since.
  double linear_tolerance_ = 0.0;
  double stall_mark_ = INFINITY;
  int since_mark_ = 0;
  // The steady start: whether it is still to come or running, its solver
  // (while it runs), the state before its iteration, its iterations and
  // the quiet ones running.
  bool starting_ = false;
  std::unique_ptr<LuSgsSolver> start_;
  std::vector<double> before_;
  int start_iterations_ = 0;
  int quiet_ = 0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_NEWTON_KRYLOV_SOLVER_H_
