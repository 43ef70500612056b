#include "solver/time/multi_block_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "solver/status/status_macros.h"

namespace dynderiv::time {

bool ThreadsOverBlocks(const std::vector<int64_t>& cells, int threads) {
  if (threads <= 1 || cells.size() < 2) return false;
  std::vector<int64_t> sorted = cells;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  std::vector<int64_t> load(static_cast<size_t>(threads), 0);
  for (int64_t c : sorted) *std::min_element(load.begin(), load.end()) += c;
  const double total =
      double(std::accumulate(cells.begin(), cells.end(), int64_t{0}));
  const double longest = double(*std::max_element(load.begin(), load.end()));
  return longest <= 1.1 * total / threads;
}

MultiBlockSolver::MultiBlockSolver(
    flow::MultiBlockFlow& flow,
    std::vector<std::unique_ptr<PseudoTimeSolver>> solvers)
    : flow_(flow),
      solvers_(std::move(solvers)),
      parts_(solvers_.size()),
      u_n_(solvers_.size()),
      u_nm1_(solvers_.size()),
      physical_(solvers_.size()) {
  block_residuals_.assign(solvers_.size(), 0.0);
  for (int b = 0; b < flow_.size(); ++b) {
    cells_.push_back(flow_.block(b).CellCount());
    largest_first_.push_back(b);
  }
  std::stable_sort(largest_first_.begin(), largest_first_.end(),
                   [&](int a, int b) { return cells_[a] > cells_[b]; });
}

absl::Status MultiBlockSolver::ForEachBlock(
    const std::function<absl::Status(int)>& solve) {
  const int n = flow_.size();
  std::vector<absl::Status> status(static_cast<size_t>(n));
  const int threads = omp_get_max_threads();
  if (over_blocks_ && ThreadsOverBlocks(cells_, threads)) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int i = 0; i < n; ++i) {
      // This thread's own parallel regions (the block's kernels) run on
      // it alone.
      omp_set_num_threads(1);
      const int b = largest_first_[i];
      status[b] = solve(b);
    }
  } else {
    for (int b = 0; b < n; ++b) status[b] = solve(b);
  }
  for (int b = 0; b < n; ++b) {
    if (!status[b].ok()) return InBlock(b, status[b]);
  }
  return absl::OkStatus();
}

void MultiBlockSolver::Scatter(const std::vector<double>& u,
                               const PhysicalTimeTerms* physical) {
  for (int b = 0; b < flow_.size(); ++b) {
    flow_.Unpack(u, b, parts_[b]);
    if (physical == nullptr) continue;
    PhysicalTimeTerms& p = physical_[b];
    p = *physical;
    if (physical->u_n != nullptr) {
      flow_.Unpack(*physical->u_n, b, u_n_[b]);
      p.u_n = &u_n_[b];
    }
    if (physical->u_nm1 != nullptr && physical->a2 != 0.0) {
      flow_.Unpack(*physical->u_nm1, b, u_nm1_[b]);
      p.u_nm1 = &u_nm1_[b];
    }
  }
  flow_.Exchange(parts_);
  flow_.ExchangeCellFields(parts_);
}

void MultiBlockSolver::Gather(std::vector<double>& u) {
  residual_.resize(u.size());
  for (int b = 0; b < flow_.size(); ++b) {
    flow_.Pack(parts_[b], b, u);
    const std::vector<double>& r = solvers_[b]->residual();
    std::copy(r.begin(), r.end(), residual_.begin() + flow_.Offset(b));
  }
}

absl::Status MultiBlockSolver::InBlock(int b,
                                       const absl::Status& status) const {
  return absl::Status(status.code(),
                      absl::StrCat("block ", b, ": ", status.message()));
}

absl::StatusOr<IterationReport> MultiBlockSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  Scatter(u, physical);
  std::vector<IterationReport> reports(solvers_.size());
  RETURN_IF_ERROR(ForEachBlock([&](int b) -> absl::Status {
    ASSIGN_OR_RETURN(
        reports[b],
        solvers_[b]->Iterate(parts_[b], cfl,
                             physical != nullptr ? &physical_[b] : nullptr));
    return absl::OkStatus();
  }));
  IterationReport total;
  double sum = 0.0;
  for (int b = 0; b < flow_.size(); ++b) {
    const IterationReport& report = reports[b];
    sum += double(cells_[b]) * report.residual * report.residual;
    total.limited_cells += report.limited_cells;
    total.linear_iterations =
        std::max(total.linear_iterations, report.linear_iterations);
  }
  total.residual = std::sqrt(sum / double(flow_.CellCount()));
  for (int b = 0; b < flow_.size(); ++b) {
    block_residuals_[b] = reports[b].residual;
  }
  total_residual_ = total.residual;
  Gather(u);
  return total;
}

absl::StatusOr<double> MultiBlockSolver::ResidualNorm(
    std::vector<double>& u, const PhysicalTimeTerms* physical) {
  Scatter(u, physical);
  std::vector<double> norms(solvers_.size());
  RETURN_IF_ERROR(ForEachBlock([&](int b) -> absl::Status {
    ASSIGN_OR_RETURN(
        norms[b],
        solvers_[b]->ResidualNorm(
            parts_[b], physical != nullptr ? &physical_[b] : nullptr));
    return absl::OkStatus();
  }));
  double sum = 0.0;
  for (int b = 0; b < flow_.size(); ++b) {
    sum += double(cells_[b]) * norms[b] * norms[b];
  }
  Gather(u);
  return std::sqrt(sum / double(flow_.CellCount()));
}

void MultiBlockSolver::BeginStep() {
  for (auto& s : solvers_) s->BeginStep();
}

double MultiBlockSolver::last_cfl() const {
  double cfl = 0.0;
  for (const auto& s : solvers_) {
    const double c = s->last_cfl();
    if (c > 0.0) cfl = cfl > 0.0 ? std::min(cfl, c) : c;
  }
  return cfl;
}

// Each block is asked for the goal times its share of the last total, so
// a block below the total (a supersonic forebody) converges further than
// the goal where another (its wake) is above it. Under block-Jacobi the
// lagging block is fed through the interfaces by the others' changes: on
// the cone-cylinder pitching with its wake (docs/validation.md §5) the
// forebody kept its line iterations at the goal's pace and the wake,
// three times its residual, could go no faster, so 44 of 48 steps stopped
// at the cap; told this share, the forebody took Newton, and 8 did.
// Blocks of equal residuals get the goal itself, a single block too.
void MultiBlockSolver::SetGoal(double target_residual, int iterations_left) {
  for (int b = 0; b < flow_.size(); ++b) {
    const double share =
        total_residual_ > 0.0
            ? std::min(1.0, block_residuals_[b] / total_residual_)
            : 1.0;
    solvers_[b]->SetGoal(target_residual * share, iterations_left);
  }
}

}  // namespace dynderiv::time
