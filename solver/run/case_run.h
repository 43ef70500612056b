#ifndef DYNDERIV_SOLVER_RUN_CASE_RUN_H_
#define DYNDERIV_SOLVER_RUN_CASE_RUN_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/ident/derivative.h"
#include "solver/ident/time_history.h"
#include "solver/loads/force_integrator.h"
#include "solver/loads/wall_y_plus.h"
#include "solver/run/cancel_token.h"
#include "solver/run/run_observer.h"
#include "solver/run/steady_run.h"
#include "solver/spec/flow_setup.h"
#include "solver/spec/run_plan.h"

namespace dynderiv::run {

struct RunControls {
  const CancelToken* cancel = nullptr;
  std::vector<RunObserver*> observers;
  // Unsteady runs: where the checkpoint lives (empty: none), and whether
  // to continue from it. A checkpoint of another spec or grid is refused.
  std::string checkpoint_path;
  bool resume = false;
  uint64_t spec_fingerprint = 0;
};

// One harmonic-balance solve of a case (numerics.time_method
// harmonic_balance): its harmonics and how its iterations ended.
struct HarmonicBalanceSolve {
  int harmonics = 0;
  int iterations = 0;
  double orders_dropped = 0.0;
  bool converged = false;
  // Identified from this solve's instants (the final solve's are the
  // result's, with the standard errors widened).
  std::vector<ident::IdentifiedDerivative> derivatives;
};

// What a case produced.
struct CaseResult {
  spec::MotionKind kind = spec::MotionKind::kSteady;
  // Steady: the solution's; rotary: the q = 0 mean of the ±q pair;
  // unsteady: the mean over the analysed cycles (free: the whole record).
  loads::Coefficients coefficients;
  // The friction part of a steady viscous case's `coefficients`.
  std::optional<loads::Coefficients> viscous_coefficients;
  // Grids with a wake block: the base's part (steady: the solution's;
  // unsteady: the mean over the analysed cycles, as `coefficients`).
  std::optional<loads::Coefficients> base_coefficients;
  // And the base's area-weighted mean pressure (cp, p_b/p∞).
  std::optional<loads::MeanWallPressure> base_pressure;
  // Forced motions on a grid with a wake block: the derivatives of the
  // base's loads alone, over the same window as `identification` (the
  // forebody's are the difference).
  std::optional<ident::IdentificationResult> base_identification;
  // y⁺ of the first cell over the walls, viscous models: of the steady
  // solution (rotary: the +q one), or of the last physical step.
  std::optional<loads::WallYPlus> y_plus;
  // The identification (or the rotary pair's differences), rate
  // derivatives per q·Lref/V∞ (the plan's normalization is applied where
  // they are shown).
  ident::IdentificationResult identification;
  int steps = 0;   // physical steps (unsteady)
  int cycles = 0;  // whole forcing cycles completed
  bool converged = false;
  bool cancelled = false;
  // Unsteady runs: the step of the last checkpoint this run wrote (-1:
  // none, e.g. cancelled during the steady start, which is never
  // checkpointed half-converged: a resume would continue from it).
  int checkpoint_step = -1;
  std::vector<std::string> warnings;
  // The iterative solves behind the result — unsteady: the physical steps;
  // steady and rotary: the steady solves (1 or 2) — and how many of them
  // stopped short of their residual drop.
  int solves = 0;
  int unconverged_solves = 0;
  // Unsteady: every physical step; harmonic balance: the periodic
  // response over one cycle reconstructed from the instants.
  ident::TimeHistory history;
  // Harmonic balance: its solves, N − 1 (the start) then N harmonics.
  std::vector<HarmonicBalanceSolve> harmonic_balance;
  // Steady and rotary: the (last) steady solution, fields for output.
  SteadyResult steady;
};

// The largest fraction of a result's solves that may stop short of their
// residual drop for it to count as converged (IterationsConverged).
inline constexpr double kMaxUnconvergedFraction = 0.01;

// True when at most kMaxUnconvergedFraction of the solves fell short (none
// of the one or two of a steady or rotary case).
inline bool IterationsConverged(const CaseResult& r) {
  return r.unconverged_solves <= kMaxUnconvergedFraction * r.solves;
}

// Runs a validated case: steady and rotary cases by pseudo-time
// convergence, forced motions with auto-termination on the per-cycle
// identification, free vibration strongly coupled for its duration.
// Errors: FAILED_PRECONDITION for a loss of positivity or a non-finite
// load (naming the step), NOT_FOUND / DATA_LOSS / FAILED_PRECONDITION for a
// checkpoint that cannot be resumed. A cancelled run returns what it has,
// with `cancelled` set (and its checkpoint written when it has a path).
absl::StatusOr<CaseResult> RunCase(const spec::FlowSetup& setup,
                                   const spec::RunPlan& plan,
                                   const RunControls& controls);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_CASE_RUN_H_
