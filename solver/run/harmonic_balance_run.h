#ifndef DYNDERIV_SOLVER_RUN_HARMONIC_BALANCE_RUN_H_
#define DYNDERIV_SOLVER_RUN_HARMONIC_BALANCE_RUN_H_

#include "absl/status/statusor.h"
#include "solver/run/case_run.h"

namespace dynderiv::run {

// Samples per cycle of the periodic response reconstructed from the
// instants (the result's history): 64 resolve N ≤ 10 harmonics.
inline constexpr int kReconstructedSamplesPerCycle = 64;

// A forced periodic motion (pitch, plunge, flap) solved by harmonic balance
// (numerics.time_method "harmonic_balance"): the 2N + 1 instants of one
// period, each on its own posed grid, coupled by the spectral time
// derivative and converged together as one steady problem
// (time::HarmonicBalanceSolver), from the steady flow at the first
// instant's pose. N ≥ 2 is solved from the converged N − 1 solution,
// interpolated in time to the new instants; the change of the derivatives
// from N − 1 to N is the truncation part of their standard errors, the
// change over the last order of the residual's fall the iteration part,
// each added in quadrature to the identification's own.
//
// The result's history is the periodic response over one cycle,
// reconstructed from the instants by trigonometric interpolation
// (kReconstructedSamplesPerCycle samples and the cycle's end), and the
// derivatives are identified from it by the case's methods, which on a
// band-limited periodic signal read the Fourier coefficients of the
// instants exactly.
// REQUIRES: plan.kind is kPitch, kPlunge or kFlap and plan.time_method is
// kHarmonicBalance.
absl::StatusOr<CaseResult> RunHarmonicBalance(const spec::FlowSetup& setup,
                                              const spec::RunPlan& plan,
                                              const RunControls& controls);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_HARMONIC_BALANCE_RUN_H_
