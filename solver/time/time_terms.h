#ifndef DYNDERIV_SOLVER_TIME_TIME_TERMS_H_
#define DYNDERIV_SOLVER_TIME_TIME_TERMS_H_

#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "solver/flow/flow_block.h"
#include "solver/flow/ideal_gas.h"
#include "solver/flow/residual.h"
#include "solver/time/pseudo_time_solver.h"

// What every pseudo-time solver does around its relaxation.
namespace dynderiv::time {

// FAILED_PRECONDITION naming the first cell (k-plane by k-plane, so the same
// cell for any number of threads) with a non-positive density or pressure
// or a non-finite energy.
absl::Status CheckPositivity(const flow::FlowBlock& block,
                             const flow::IdealGas& gas,
                             const std::vector<double>& u);

// Adds V·(a0·U + a1·Uⁿ + a2·Uⁿ⁻¹)/Δt to the residual `r` (when `physical`
// is not null) and returns the RMS over the cells of r's density component
// per unit volume, summed plane by plane so that it does not depend on the
// number of threads.
double AddPhysicalTimeTerms(const flow::FlowBlock& block,
                            const PhysicalTimeTerms* physical,
                            const std::vector<double>& u,
                            std::vector<double>& r);

// R*(u) into `r` (R(u) and, when `physical` is not null, the physical-time
// terms) after the positivity check of `u`; returns its RMS as above. The
// first thing every pseudo-time iteration does.
absl::StatusOr<double> EvaluateDualTimeResidual(
    flow::ResidualEvaluator& residual, const PhysicalTimeTerms* physical,
    std::vector<double>& u, std::vector<double>& r);

// u += α·Δu cell by cell with the largest α ≤ 1 that changes the cell's
// density and pressure by at most `limit` (relative); returns the number of
// cells whose update was scaled down. The guard of the implicit solvers'
// first iterations from a uniform start.
// REQUIRES: 0 < limit <= 1; u and du in FlowBlock::Cell indexing.
int64_t ApplyLimitedUpdate(const flow::FlowBlock& block,
                           const flow::IdealGas& gas,
                           const std::vector<double>& du, double limit,
                           std::vector<double>& u);

// The interior cells whose density or pressure differs between `before`
// and `after` by more than `limit` (relative to before): those
// ApplyLimitedUpdate would have held.
// REQUIRES: both states positive; FlowBlock::Cell indexing.
int64_t CountLargeChanges(const flow::FlowBlock& block,
                          const flow::IdealGas& gas,
                          const std::vector<double>& before,
                          const std::vector<double>& after, double limit);

// Σλ over the six faces of cell (i, j, k), from the last Evaluate: the
// cell's local pseudo-time step is Δτ = CFL·V/Σλ.
inline double SpectralRadiusSum(const flow::ResidualEvaluator& residual, int i,
                                int j, int k) {
  const flow::FlowBlock& b = residual.block();
  const flow::FaceSet &fi = b.Faces(0), &fj = b.Faces(1), &fk = b.Faces(2);
  const std::vector<double>&li = residual.SpectralRadius(0),
        &lj = residual.SpectralRadius(1), &lk = residual.SpectralRadius(2);
  return li[fi.Index(i, j, k)] + li[fi.Index(i + 1, j, k)] +
         lj[fj.Index(i, j, k)] + lj[fj.Index(i, j + 1, k)] +
         lk[fk.Index(i, j, k)] + lk[fk.Index(i, j, k + 1)];
}

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_TIME_TERMS_H_
