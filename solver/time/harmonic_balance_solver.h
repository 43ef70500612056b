#ifndef DYNDERIV_SOLVER_TIME_HARMONIC_BALANCE_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_HARMONIC_BALANCE_SOLVER_H_

#include <memory>
#include <vector>

#include "solver/flow/multi_block_flow.h"
#include "solver/time/pseudo_time_solver.h"
#include "solver/time/time_spectral_operator.h"

namespace dynderiv::time {

// The harmonic-balance (time-spectral) system of a periodic flow as one
// steady problem: for the K = 2N + 1 instants of a period, each on its own
// posed grid,
//   R_j(U_j) + V·Σ_m D_jm·U_m = 0,  j = 0 … K − 1,
// with D the spectral derivative (TimeSpectralOperator). The state is the
// instants' states one after the other.
//
// Each iteration takes one pseudo-time iteration of every instant's own
// solver (numerics.inner_solver), instant after instant, with the coupling
// to the others taken from their latest states: Gauss–Seidel over the
// instants, so every instant's implicit operator is its dual-time one and
// the spectral coupling is lagged (the block-Jacobi form of Sicot, Puigt &
// Montagnac, AIAA J. 46(5), 2008, and of SU2, which take the coupling from
// the last iteration, took 7 times the iterations here at k = 1, N = 3 at
// its best diagonal (10, against 1) and lost positivity below 3;
// docs/harmonic_balance.md). D_jj = 0
// gives the instant's operator no term of its own, and a coupling lagged
// alone is unstable where the pseudo-time step is long next to 1/(N·ω)
// (large cells at a high CFL, high k·N): the solver adds σ·V·(U_j − U_j^lag)
// to the instant's residual, σ = `diagonal`·N·ω, which is zero at
// convergence and puts σ·V on the diagonal of the instant's operator (as
// the a0/Δt of the dual-time terms: the a0·V/Δt of BDF).
//
// With more instants M than the 2N + 1 of the N harmonics
// (op.oversampled()), the equations are those of the oversampled harmonic
// balance (Lindblad et al., J. Sci. Comput. 91:65, 2022): the residuals
// projected onto the N harmonics, P·R + V·D·U = 0, with U itself of N
// harmonics. An iteration evaluates every instant's R first and adds
// V⁻¹·(P·R − R)_j, lagged as the coupling is, to instant j's term, so each
// instant relaxes its projected residual with its own operator; after the
// sweep the states are projected, U ← P·U, which removes the modes above N
// that the projected equations do not determine. Dealiasing: a shock that
// sweeps over a cell makes its residual a near square wave in time, whose
// harmonics above N fold back onto the first ones where M = 2N + 1.
//
// The converged solution does not depend on the order of the instants; the
// iterates do, and are the same for any number of threads.
class HarmonicBalanceSolver : public PseudoTimeSolver {
 public:
  // REQUIRES: instants.size() == op.instants(); instant j's solver was
  // made on the flow posed at t_0 + op.Offset(j), and every instant's
  // state has `state_size` doubles; diagonal >= 0. Oversampled:
  // flows.size() == op.instants(), flows[j] instant j's flow (without a
  // turbulence model: the state is the five flow variables), outliving
  // this; otherwise `flows` may be empty.
  HarmonicBalanceSolver(const TimeSpectralOperator& op,
                        std::vector<std::unique_ptr<PseudoTimeSolver>> instants,
                        size_t state_size, double diagonal,
                        std::vector<flow::MultiBlockFlow*> flows = {});

  // `u` holds the K states one after the other. The report's residual is
  // the RMS over the instants of theirs (each the RMS over the cells of
  // the density residual per unit volume, the spectral term included);
  // a positivity failure names the instant. REQUIRES: physical == nullptr
  // (the spectral term is this problem's time derivative).
  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override;
  const std::vector<double>& residual() const override { return residual_; }
  void BeginStep() override;
  double last_cfl() const override;
  void SetGoal(double target_residual, int iterations_left) override;

  PseudoTimeSolver& instant(int j) { return *solvers_[j]; }

 private:
  // u into the instants' states.
  void Scatter(const std::vector<double>& u);
  // Instant j's spectral term from the states as they are: physical_[j]
  // adds V·(σ·U_j + B_j) with B_j = Σ_m D_jm·U_m − σ·U_j (and, oversampled,
  // the projection's part of the residual, alias_[j]).
  void Couple(int j);
  // Oversampled: every instant's R, then alias_[j] = V⁻¹·(P·R − R)_j.
  // A positivity failure names the instant.
  absl::Status ProjectResiduals();
  // Oversampled: U ← P·U.
  void ProjectStates();
  // The instants' residuals, one after the other, into residual_.
  void GatherResiduals();
  absl::Status InInstant(int j, const absl::Status& status) const;

  const TimeSpectralOperator op_;
  std::vector<std::unique_ptr<PseudoTimeSolver>> solvers_;
  size_t state_size_;
  double sigma_;
  std::vector<std::vector<double>> states_, coupling_;
  // Oversampled only.
  std::vector<flow::MultiBlockFlow*> flows_;
  std::vector<double> inverse_volume_;  // per state entry; 0 at ghosts
  std::vector<std::vector<double>> spatial_, alias_;
  std::vector<PhysicalTimeTerms> physical_;
  std::vector<double> residual_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_HARMONIC_BALANCE_SOLVER_H_
