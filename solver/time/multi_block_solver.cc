#include "solver/time/multi_block_solver.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace dynderiv::time {

MultiBlockSolver::MultiBlockSolver(
    flow::MultiBlockFlow& flow,
    std::vector<std::unique_ptr<PseudoTimeSolver>> solvers)
    : flow_(flow),
      solvers_(std::move(solvers)),
      parts_(solvers_.size()),
      u_n_(solvers_.size()),
      u_nm1_(solvers_.size()),
      physical_(solvers_.size()) {}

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
  IterationReport total;
  double sum = 0.0;
  for (int b = 0; b < flow_.size(); ++b) {
    auto report = solvers_[b]->Iterate(
        parts_[b], cfl, physical != nullptr ? &physical_[b] : nullptr);
    if (!report.ok()) return InBlock(b, report.status());
    const double cells = double(flow_.block(b).CellCount());
    sum += cells * report->residual * report->residual;
    total.limited_cells += report->limited_cells;
    total.linear_iterations =
        std::max(total.linear_iterations, report->linear_iterations);
  }
  total.residual = std::sqrt(sum / double(flow_.CellCount()));
  Gather(u);
  return total;
}

absl::StatusOr<double> MultiBlockSolver::ResidualNorm(
    std::vector<double>& u, const PhysicalTimeTerms* physical) {
  Scatter(u, physical);
  double sum = 0.0;
  for (int b = 0; b < flow_.size(); ++b) {
    auto norm = solvers_[b]->ResidualNorm(
        parts_[b], physical != nullptr ? &physical_[b] : nullptr);
    if (!norm.ok()) return InBlock(b, norm.status());
    sum += double(flow_.block(b).CellCount()) * *norm * *norm;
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

void MultiBlockSolver::SetGoal(double target_residual, int iterations_left) {
  for (auto& s : solvers_) s->SetGoal(target_residual, iterations_left);
}

}  // namespace dynderiv::time
