#ifndef DYNDERIV_SOLVER_TIME_MULTI_BLOCK_SOLVER_H_
#define DYNDERIV_SOLVER_TIME_MULTI_BLOCK_SOLVER_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "solver/flow/multi_block_flow.h"
#include "solver/time/pseudo_time_solver.h"

namespace dynderiv::time {

// The pseudo-time iteration of a multi-block grid, block-Jacobi over its
// blocks: each iteration exchanges the interface ghosts once (and, for a
// viscous flow, the donors' gradients), then every block's own solver
// (numerics.inner_solver) takes its iteration with the neighbours' cells
// held, the interface coupling lagged by one iteration
// (the block iteration of CFL3D and OVERFLOW; Thomas, Krist & Anderson,
// AIAA J. 28(2), 1990, for the structured multi-block form). The
// implicit operators stop at the block's faces, so a block's Newton or
// line solve is exact within it and an interface's influence crosses one
// block per iteration. All blocks start from the same exchanged state, so
// the result does not depend on the order of the blocks or on the threads.
//
// Threads go over the blocks, each block solved by one thread, where the
// blocks share out evenly among the threads (ThreadsOverBlocks), and within
// each block otherwise. Whole blocks at once spare the barrier that ends
// every sweep inside a block; the bits are the same either way.
//
// The whole state is MultiBlockFlow's one vector; the blocks' solvers work
// on their parts.
// Whether `threads` threads finish blocks of `cells` sooner each taking
// whole blocks (largest first, to whichever thread is free) than all of
// them working inside each block in turn: true when that schedule's
// longest thread carries at most 10 % more than an even share.
bool ThreadsOverBlocks(const std::vector<int64_t>& cells, int threads);

class MultiBlockSolver : public PseudoTimeSolver {
 public:
  // REQUIRES: solvers[b] was made on flow.residual(b); `flow` outlives
  // this.
  MultiBlockSolver(flow::MultiBlockFlow& flow,
                   std::vector<std::unique_ptr<PseudoTimeSolver>> solvers);

  // The blocks' reports combined: the RMS over every cell of the grid,
  // the limited cells summed, the most linear iterations of any block. A
  // positivity failure names the block.
  absl::StatusOr<IterationReport> Iterate(
      std::vector<double>& u, double cfl,
      const PhysicalTimeTerms* physical) override;
  absl::StatusOr<double> ResidualNorm(
      std::vector<double>& u, const PhysicalTimeTerms* physical) override;
  const std::vector<double>& residual() const override { return residual_; }
  void BeginStep() override;
  // The smallest CFL a block's solver chose (0 when none chooses its own).
  double last_cfl() const override;
  // Each block's solver is told the goal times min(1, its residual over
  // the total's) of the last Iterate.
  void SetGoal(double target_residual, int iterations_left) override;

  // False keeps the threads within the blocks whatever ThreadsOverBlocks
  // says (the benchmark's comparison).
  void set_threads_over_blocks(bool allowed) { over_blocks_ = allowed; }

 private:
  // Splits u (and the physical levels) into the blocks' parts and
  // exchanges the interfaces.
  void Scatter(const std::vector<double>& u, const PhysicalTimeTerms* physical);
  // The parts back into u, and the blocks' residuals into residual_.
  void Gather(std::vector<double>& u);
  absl::Status InBlock(int b, const absl::Status& status) const;

  // Runs `solve(b)` for every block, over the blocks or within each as
  // ThreadsOverBlocks says for the threads at hand; the first error, in
  // block order, named by its block.
  absl::Status ForEachBlock(const std::function<absl::Status(int)>& solve);

  flow::MultiBlockFlow& flow_;
  std::vector<std::unique_ptr<PseudoTimeSolver>> solvers_;
  // The last Iterate's residual of each block, and of all of them (0:
  // none yet): SetGoal's shares.
  std::vector<double> block_residuals_;
  double total_residual_ = 0.0;
  // The blocks, largest first: the order they are handed to threads.
  std::vector<int> largest_first_;
  std::vector<int64_t> cells_;
  bool over_blocks_ = true;
  std::vector<std::vector<double>> parts_, u_n_, u_nm1_;
  std::vector<PhysicalTimeTerms> physical_;
  std::vector<double> residual_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_MULTI_BLOCK_SOLVER_H_
