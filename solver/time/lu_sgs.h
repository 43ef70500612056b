#ifndef DYNDERIV_SOLVER_TIME_LU_SGS_H_
#define DYNDERIV_SOLVER_TIME_LU_SGS_H_

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/flow/residual.h"
#include "solver/time/pseudo_time_solver.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

// Matrix-free LU-SGS (Yoon & Jameson, AIAA J. 26(9), 1988) in pseudo time
// with local time steps Δτ = CFL·V/Σλ: the implicit operator is factored as
// (D + L)·D⁻¹·(D + U) with the spectral-radius diagonal
// D = Σλ·(1/CFL + ½) + a0·V/Δt, and the off-diagonal products
// ½(ΔF − λ·ΔU) of the neighbours evaluated as flux differences.
//
// The sweeps run over i-lines grouped in planes j + k = const (the
// hyperplane ordering of Yoon & Jameson, by lines): a line depends only on
// lines of the plane before, so threads share a plane, every line streams
// through memory, and the result is bit-identical to the serial
// lexicographic sweep for any number of threads.
class LuSgsSolver : public PseudoTimeSolver {
 public:
  explicit LuSgsSolver(flow::ResidualEvaluator& residual);

  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override {
    return EvaluateDualTimeResidual(residual_, physical, u, r_);
  }
  const std::vector<double>& residual() const override { return r_; }

 private:
  void UpdateCell(int i, int j, int k, const std::vector<double>& u,
                  bool forward);

  flow::ResidualEvaluator& residual_;
  const flow::FlowBlock& block_;
  std::vector<double> r_, du_, diagonal_;
  // The (j, k) i-lines of each plane j + k = h, and where each plane starts.
  std::vector<std::array<int, 2>> plane_lines_;
  std::vector<int64_t> plane_start_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_LU_SGS_H_
