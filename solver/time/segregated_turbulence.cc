#include "solver/time/segregated_turbulence.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_format.h"
#include "solver/status/status_macros.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {

using flow::kVars;

SegregatedTurbulenceSolver::SegregatedTurbulenceSolver(
    std::unique_ptr<PseudoTimeSolver> flow, flow::ResidualEvaluator& residual,
    bool plane_order)
    : flow_(std::move(flow)), residual_(residual), plane_order_(plane_order) {
  const size_t cells = size_t(residual.block().CellCount());
  r_.assign(cells, 0.0);
  diagonal_.assign(cells, 0.0);
  delta_.assign(cells, 0.0);
}

absl::StatusOr<IterationReport> SegregatedTurbulenceSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  ASSIGN_OR_RETURN(IterationReport report, flow_->Iterate(u, cfl, physical));
  const double flow_cfl = flow_->last_cfl();
  RETURN_IF_ERROR(
      RelaxTurbulence(u, flow_cfl > 0.0 ? flow_cfl : cfl, physical));
  report.residual = Combined(report.residual);
  return report;
}

absl::StatusOr<double> SegregatedTurbulenceSolver::ResidualNorm(
    std::vector<double>& u, const PhysicalTimeTerms* physical) {
  ASSIGN_OR_RETURN(const double flow, flow_->ResidualNorm(u, physical));
  EvaluateTurbulence(u, 0.0, physical);
  return Combined(flow);
}

double SegregatedTurbulenceSolver::Combined(double flow_residual) const {
  return std::max(flow_residual, turbulence_residual_ /
                                     flow::SpalartAllmaras::kFreestreamNuTilde);
}

namespace {

// The tridiagonal system of line (i, j) along k with the other directions'
// couplings to the latest Δ on the right, by the Thomas algorithm.
void SolveLine(const flow::FlowBlock& b, const flow::SpalartAllmaras& sa,
               const std::vector<double>& diagonal,
               const std::vector<double>& r, int i, int j, double* delta) {
  const int ci = b.ci(), cj = b.cj(), ck = b.ck();
  const flow::FaceSet &fi = b.Faces(0), &fj = b.Faces(1), &fk = b.Faces(2);
  const std::vector<double>&il = sa.HighToLow(0), &ih = sa.LowToHigh(0),
        &jl = sa.HighToLow(1), &jh = sa.LowToHigh(1), &kl = sa.HighToLow(2),
        &kh = sa.LowToHigh(2);
  std::vector<double> c_prime(static_cast<size_t>(ck)),
      d_prime(static_cast<size_t>(ck));
  auto at = [&](int ii, int jj, int kk) {
    return ii + int64_t{ci} * (jj + int64_t{cj} * kk);
  };
  for (int k = 0; k < ck; ++k) {
    const int64_t n = at(i, j, k);
    double rhs = -r[n];
    if (i > 0) rhs -= il[fi.Index(i, j, k)] * delta[at(i - 1, j, k)];
    if (i < ci - 1) rhs -= ih[fi.Index(i + 1, j, k)] * delta[at(i + 1, j, k)];
    if (j > 0) rhs -= jl[fj.Index(i, j, k)] * delta[at(i, j - 1, k)];
    if (j < cj - 1) rhs -= jh[fj.Index(i, j + 1, k)] * delta[at(i, j + 1, k)];
    const double lower = k > 0 ? kl[fk.Index(i, j, k)] : 0.0;
    const double upper = k < ck - 1 ? kh[fk.Index(i, j, k + 1)] : 0.0;
    const double pivot =
        diagonal[n] - (k > 0 ? lower * c_prime[size_t(k - 1)] : 0.0);
    c_prime[size_t(k)] = upper / pivot;
    d_prime[size_t(k)] =
        (rhs - (k > 0 ? lower * d_prime[size_t(k - 1)] : 0.0)) / pivot;
  }
  for (int k = ck - 1; k >= 0; --k) {
    double x = d_prime[size_t(k)];
    if (k < ck - 1) x -= c_prime[size_t(k)] * delta[at(i, j, k + 1)];
    delta[at(i, j, k)] = x;
  }
}

}  // namespace

void RelaxTurbulenceLines(const flow::FlowBlock& block,
                          const flow::SpalartAllmaras& model,
                          const std::vector<double>& diagonal,
                          const std::vector<double>& r, int sweeps,
                          bool plane_order, std::vector<double>& delta) {
  const int ci = block.ci(), cj = block.cj();
  if (!plane_order) {
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic)
        for (int j = 0; j < cj; ++j) {
          for (int i = (j + colour) % 2; i < ci; i += 2) {
            SolveLine(block, model, diagonal, r, i, j, delta.data());
          }
        }
      }
    }
    return;
  }
  // Plane by plane of i, forward then back, each plane's lines red then
  // black in j (the model's operator couples no periodic seam): ν̃ is
  // carried along the flow across the grid in one sweep.
  auto plane = [&](int i) {
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic)
      for (int j = colour; j < cj; j += 2) {
        SolveLine(block, model, diagonal, r, i, j, delta.data());
      }
    }
  };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (int i = 0; i < ci; ++i) plane(i);
    for (int i = ci - 2; i >= 0; --i) plane(i);
  }
}

void SegregatedTurbulenceSolver::EvaluateTurbulence(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  const flow::FlowBlock& b = residual_.block();
  residual_.UpdateGhostsAndPrimitive(u);
  flow::SpalartAllmaras& sa = *residual_.turbulence();
  const int64_t tail = kVars * b.StoredCells();
  const double* nu = u.data() + tail;
  sa.Evaluate(residual_.primitive(), nu, r_);
  const int ci = b.ci(), cj = b.cj(), ck = b.ck();
  const double* nu_n = physical ? physical->u_n->data() + tail : nullptr;
  const double* nu_nm1 = physical && physical->a2 != 0.0
                             ? physical->u_nm1->data() + tail
                             : nullptr;
  std::vector<double> plane_sums(size_t(ck), 0.0);
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    double sum = 0.0;
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t n = i + int64_t{ci} * (j + int64_t{cj} * k);
        const int64_t c = b.Cell(i, j, k);
        const double volume = b.Volume(i, j, k);
        double diagonal = sa.Diagonal()[n];
        if (cfl > 0.0) diagonal += SpectralRadiusSum(residual_, i, j, k) / cfl;
        if (physical) {
          double dt_term = physical->a0 * nu[c] + physical->a1 * nu_n[c];
          if (nu_nm1 != nullptr) dt_term += physical->a2 * nu_nm1[c];
          r_[n] += volume * dt_term / physical->dt;
          diagonal += physical->a0 * volume / physical->dt;
        }
        diagonal_[n] = diagonal;
        delta_[n] = 0.0;
        sum += (r_[n] / volume) * (r_[n] / volume);
      }
    }
    plane_sums[size_t(k)] = sum;
  }
  double total = 0.0;
  for (double s : plane_sums) total += s;
  turbulence_residual_ = std::sqrt(total / double(b.CellCount()));
}

absl::Status SegregatedTurbulenceSolver::RelaxTurbulence(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  EvaluateTurbulence(u, cfl, physical);
  const flow::FlowBlock& b = residual_.block();
  const flow::SpalartAllmaras& sa = *residual_.turbulence();
  double* nu = u.data() + kVars * b.StoredCells();
  const int ci = b.ci(), cj = b.cj(), ck = b.ck();
  RelaxTurbulenceLines(b, sa, diagonal_, r_, kSweeps, plane_order_, delta_);
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t n = i + int64_t{ci} * (j + int64_t{cj} * k);
        const int64_t c = b.Cell(i, j, k);
        // At most a change of max(|ν̃|, ν∞) a step: at Newton's CFL the
        // approximate Jacobian's step can overshoot by orders where ν̃ is
        // small (the pitching diamond's trailing-edge seam went to NaN).
        const double limit = std::max(std::abs(nu[c]), 1.0);
        const double next =
            nu[c] + kRelaxation * std::clamp(delta_[n], -limit, limit);
        if (!std::isfinite(next)) {
          return absl::FailedPreconditionError(absl::StrFormat(
              "the turbulence model's nu_tilde is not finite at cell i=%d "
              "j=%d k=%d",
              i, j, k));
        }
        nu[c] = next;
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::time
