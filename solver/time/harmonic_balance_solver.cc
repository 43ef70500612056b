#include "solver/time/harmonic_balance_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "solver/status/status_macros.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

HarmonicBalanceSolver::HarmonicBalanceSolver(
    const TimeSpectralOperator& op,
    std::vector<std::unique_ptr<PseudoTimeSolver>> instants, size_t state_size,
    double diagonal, std::vector<flow::MultiBlockFlow*> flows)
    : op_(op),
      solvers_(std::move(instants)),
      state_size_(state_size),
      sigma_(diagonal * op.spectral_radius()),
      flows_(std::move(flows)) {
  assert(int(solvers_.size()) == op_.instants() && diagonal >= 0.0);
  const int k = op_.instants();
  states_.assign(k, std::vector<double>(state_size_));
  coupling_.assign(k, std::vector<double>(state_size_));
  physical_.resize(k);
  for (int j = 0; j < k; ++j) {
    PhysicalTimeTerms& t = physical_[j];
    t.dt = 1.0;
    t.a0 = sigma_;
    t.a1 = 1.0;
    t.a2 = 0.0;
    t.u_n = &coupling_[j];
  }
  if (!op_.oversampled()) return;
  assert(int(flows_.size()) == k);
  const flow::MultiBlockFlow& f = *flows_[0];
  assert(f.StateSize() == state_size_);
  inverse_volume_.assign(state_size_, 0.0);
  for (int b = 0; b < f.size(); ++b) {
    const flow::FlowBlock& block = f.block(b);
    assert(f.residual(b).StateSize() ==
           size_t(flow::kVars * block.StoredCells()));
    for (int kk = 0; kk < block.ck(); ++kk) {
      for (int jj = 0; jj < block.cj(); ++jj) {
        for (int ii = 0; ii < block.ci(); ++ii) {
          const size_t c =
              f.Offset(b) + flow::kVars * size_t(block.Cell(ii, jj, kk));
          for (int v = 0; v < flow::kVars; ++v) {
            inverse_volume_[c + v] = 1.0 / block.Volume(ii, jj, kk);
          }
        }
      }
    }
  }
  spatial_.assign(k, std::vector<double>(state_size_));
  alias_.assign(k, std::vector<double>(state_size_));
}

void HarmonicBalanceSolver::Scatter(const std::vector<double>& u) {
  const size_t n = state_size_;
  for (int j = 0; j < op_.instants(); ++j) {
    std::copy(u.begin() + j * n, u.begin() + (j + 1) * n, states_[j].begin());
  }
}

void HarmonicBalanceSolver::Couple(int j) {
  const int k = op_.instants();
  std::vector<double>& b = coupling_[j];
#pragma omp parallel for schedule(static)
  for (int64_t c = 0; c < int64_t(state_size_); ++c) {
    double sum = -sigma_ * states_[j][c];
    for (int m = 0; m < k; ++m) {
      if (m != j) sum += op_.Derivative(j, m) * states_[m][c];
    }
    if (!alias_.empty()) sum += alias_[j][c];
    b[c] = sum;
  }
}

absl::Status HarmonicBalanceSolver::ProjectResiduals() {
  const int k = op_.instants();
  std::vector<double> part;
  for (int j = 0; j < k; ++j) {
    // The projected states of the last iteration are checked before R
    // is taken of them, so a failure names its own instant.
    flow::MultiBlockFlow& f = *flows_[j];
    for (int b = 0; b < f.size(); ++b) {
      f.Unpack(states_[j], b, part);
      absl::Status ok = CheckPositivity(f.block(b), f.residual(b).gas(), part);
      if (!ok.ok()) return InInstant(j, ok);
    }
    f.Evaluate(states_[j], spatial_[j]);
  }
#pragma omp parallel for schedule(static)
  for (int64_t c = 0; c < int64_t(state_size_); ++c) {
    for (int j = 0; j < k; ++j) {
      double projected = 0.0;
      for (int m = 0; m < k; ++m) {
        projected += op_.Project(j, m) * spatial_[m][c];
      }
      alias_[j][c] = (projected - spatial_[j][c]) * inverse_volume_[c];
    }
  }
  return absl::OkStatus();
}

void HarmonicBalanceSolver::ProjectStates() {
  const int k = op_.instants();
#pragma omp parallel
  {
    std::vector<double> values(k);
#pragma omp for schedule(static)
    for (int64_t c = 0; c < int64_t(state_size_); ++c) {
      for (int m = 0; m < k; ++m) values[m] = states_[m][c];
      for (int j = 0; j < k; ++j) {
        double projected = 0.0;
        for (int m = 0; m < k; ++m) projected += op_.Project(j, m) * values[m];
        states_[j][c] = projected;
      }
    }
  }
}

void HarmonicBalanceSolver::GatherResiduals() {
  residual_.clear();
  for (const auto& s : solvers_) {
    residual_.insert(residual_.end(), s->residual().begin(),
                     s->residual().end());
  }
}

absl::Status HarmonicBalanceSolver::InInstant(
    int j, const absl::Status& status) const {
  return absl::Status(status.code(), absl::StrCat("harmonic-balance instant ",
                                                  j, ": ", status.message()));
}

absl::StatusOr<IterationReport> HarmonicBalanceSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  assert(physical == nullptr && u.size() == state_size_ * op_.instants());
  (void)physical;
  Scatter(u);
  if (op_.oversampled()) RETURN_IF_ERROR(ProjectResiduals());
  IterationReport report;
  double squares = 0.0;
  for (int j = 0; j < op_.instants(); ++j) {
    Couple(j);
    auto r = solvers_[j]->Iterate(states_[j], cfl, &physical_[j]);
    if (!r.ok()) return InInstant(j, r.status());
    squares += r->residual * r->residual;
    report.limited_cells += r->limited_cells;
    report.linear_iterations =
        std::max(report.linear_iterations, r->linear_iterations);
  }
  report.residual = std::sqrt(squares / op_.instants());
  if (op_.oversampled()) ProjectStates();
  const size_t n = state_size_;
  for (int j = 0; j < op_.instants(); ++j) {
    std::copy(states_[j].begin(), states_[j].end(), u.begin() + j * n);
  }
  GatherResiduals();
  return report;
}

absl::StatusOr<double> HarmonicBalanceSolver::ResidualNorm(
    std::vector<double>& u, const PhysicalTimeTerms* physical) {
  assert(physical == nullptr && u.size() == state_size_ * op_.instants());
  (void)physical;
  Scatter(u);
  if (op_.oversampled()) RETURN_IF_ERROR(ProjectResiduals());
  double squares = 0.0;
  for (int j = 0; j < op_.instants(); ++j) {
    Couple(j);
    auto r = solvers_[j]->ResidualNorm(states_[j], &physical_[j]);
    if (!r.ok()) return InInstant(j, r.status());
    squares += *r * *r;
  }
  GatherResiduals();
  return std::sqrt(squares / op_.instants());
}

void HarmonicBalanceSolver::BeginStep() {
  for (auto& s : solvers_) s->BeginStep();
}

double HarmonicBalanceSolver::last_cfl() const {
  double cfl = 0.0;
  for (const auto& s : solvers_) {
    const double c = s->last_cfl();
    if (c > 0.0) cfl = cfl > 0.0 ? std::min(cfl, c) : c;
  }
  return cfl;
}

void HarmonicBalanceSolver::SetGoal(double target_residual,
                                    int iterations_left) {
  for (auto& s : solvers_) s->SetGoal(target_residual, iterations_left);
}

}  // namespace dynderiv::time
