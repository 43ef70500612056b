#include "solver/time/time_terms.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "solver/status/status_macros.h"

namespace dynderiv::time {

using flow::kVars;

absl::Status CheckPositivity(const flow::FlowBlock& block,
                             const flow::IdealGas& gas,
                             const std::vector<double>& u) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
  // The first bad cell of each k-plane, then the first plane with one: the
  // same cell is named whatever the number of threads.
  std::vector<int64_t> first_bad(ck, -1);
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    for (int n = 0; n < cj * ci && first_bad[k] < 0; ++n) {
      const double* q = u.data() + kVars * block.Cell(n % ci, n / ci, k);
      const double p = gas.Pressure(q);
      if (!(q[0] > 0.0) || !(p > 0.0) || !std::isfinite(q[4])) {
        first_bad[k] = n;
      }
    }
  }
  for (int k = 0; k < ck; ++k) {
    if (first_bad[k] < 0) continue;
    const int i = int(first_bad[k] % ci), j = int(first_bad[k] / ci);
    const double* q = u.data() + kVars * block.Cell(i, j, k);
    return absl::FailedPreconditionError(absl::StrFormat(
        "the solution lost positivity at cell i=%d j=%d k=%d (density %g, "
        "pressure %g)",
        i, j, k, q[0], gas.Pressure(q)));
  }
  return absl::OkStatus();
}

double AddPhysicalTimeTerms(const flow::FlowBlock& block,
                            const PhysicalTimeTerms* physical,
                            const std::vector<double>& u,
                            std::vector<double>& r) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
  std::vector<double> plane_squares(ck, 0.0);
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        const double volume = block.Volume(i, j, k);
        if (physical != nullptr) {
          const double* un = physical->u_n->data() + kVars * c;
          const double* unm1 =
              physical->a2 != 0.0 ? physical->u_nm1->data() + kVars * c : un;
          const double* uc = u.data() + kVars * c;
          for (int v = 0; v < kVars; ++v) {
            r[kVars * c + v] += volume *
                                (physical->a0 * uc[v] + physical->a1 * un[v] +
                                 physical->a2 * unm1[v]) /
                                physical->dt;
          }
        }
        const double rho = r[kVars * c] / volume;
        plane_squares[k] += rho * rho;
      }
    }
  }
  double sum_squares = 0.0;
  for (double s : plane_squares) sum_squares += s;
  return std::sqrt(sum_squares / double(block.CellCount()));
}

int64_t ApplyLimitedUpdate(const flow::FlowBlock& block,
                           const flow::IdealGas& gas,
                           const std::vector<double>& du, double limit,
                           std::vector<double>& u) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
  int64_t limited = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : limited)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        double* q = u.data() + kVars * c;
        const double* dq = du.data() + kVars * c;
        // Along U + α·ΔU the pressure is concave wherever the density stays
        // positive, so over [0, α_end] with ρ > 0 it lies above the chord:
        // α = α_end·limit/change keeps it above (1 − limit)·p, and the
        // density likewise. Where the full update empties the cell, α_end
        // is where the density has changed by `limit`: the pressure of a
        // negative density says nothing about the segment before it.
        const double p = gas.Pressure(q);
        const double density_change = std::abs(dq[0]) / q[0];
        double end = 1.0;
        if (!(q[0] + dq[0] > 0.0) && density_change > limit) {
          end = limit / density_change;
        }
        double next[kVars];
        for (int v = 0; v < kVars; ++v) next[v] = q[v] + end * dq[v];
        const double p_next = gas.Pressure(next);
        double change =
            std::max(end * density_change, std::abs(p_next - p) / p);
        if (!std::isfinite(change) || !(p_next > 0.0)) {
          change = std::max(change, 1.0);
          if (!std::isfinite(change)) change = 1e300;
        }
        double alpha = end;
        if (change > limit) alpha = end * (limit / change);
        if (alpha < 1.0) ++limited;
        for (int v = 0; v < kVars; ++v) q[v] += alpha * dq[v];
      }
    }
  }
  return limited;
}

int64_t CountLargeChanges(const flow::FlowBlock& block,
                          const flow::IdealGas& gas,
                          const std::vector<double>& before,
                          const std::vector<double>& after, double limit) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
  int64_t large = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : large)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        const double* q0 = before.data() + kVars * c;
        const double* q1 = after.data() + kVars * c;
        const double p0 = gas.Pressure(q0);
        if (std::abs(q1[0] - q0[0]) > limit * q0[0] ||
            std::abs(gas.Pressure(q1) - p0) > limit * p0) {
          ++large;
        }
      }
    }
  }
  return large;
}

absl::StatusOr<double> EvaluateDualTimeResidual(
    flow::ResidualEvaluator& residual, const PhysicalTimeTerms* physical,
    std::vector<double>& u, std::vector<double>& r) {
  // A state handed in broken is reported where it is broken, before the
  // fluxes spread it to the neighbours.
  RETURN_IF_ERROR(CheckPositivity(residual.block(), residual.gas(), u));
  residual.Evaluate(u, r);
  return AddPhysicalTimeTerms(residual.block(), physical, u, r);
}

}  // namespace dynderiv::time
