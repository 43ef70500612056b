#include "solver/time/lu_sgs.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/flow/euler_flux.h"
#include "solver/status/status_macros.h"
#include "solver/time/time_terms.h"

namespace dynderiv::time {
namespace {

using flow::kVars;

}  // namespace

LuSgsSolver::LuSgsSolver(flow::ResidualEvaluator& residual)
    : residual_(residual), block_(residual.block()) {
  const size_t n = size_t(kVars * block_.StoredCells());
  r_.assign(n, 0.0);
  du_.assign(n, 0.0);
  diagonal_.assign(size_t(block_.StoredCells()), 0.0);
  const int cj = block_.cj(), ck = block_.ck();
  // i-lines (j, k) grouped by j + k: a line needs only the lines (j − 1, k)
  // and (j, k − 1) of the plane before.
  const int planes = cj + ck - 1;
  plane_start_.assign(planes + 1, 0);
  for (int h = 0; h < planes; ++h) {
    for (int k = 0; k < ck; ++k) {
      const int j = h - k;
      if (j >= 0 && j < cj) plane_lines_.push_back({j, k});
    }
    plane_start_[h + 1] = static_cast<int64_t>(plane_lines_.size());
  }
}

void LuSgsSolver::UpdateCell(int i, int j, int k, const std::vector<double>& u,
                             bool forward) {
  const flow::IdealGas& gas = residual_.gas();
  const std::vector<double>& w = residual_.primitive();
  const int hi[3] = {block_.ci(), block_.cj(), block_.ck()};
  {
    const int ijk[3] = {i, j, k};
    const int64_t c = block_.Cell(i, j, k);
    double sum[kVars] = {0, 0, 0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      const int step = forward ? -1 : 1;
      const int along = ijk[d] + step;
      if (along < 0 || along >= hi[d]) continue;  // a boundary: explicit
      const flow::FaceSet& faces = block_.Faces(d);
      int f[3] = {i, j, k};
      if (!forward) f[d] += 1;
      const int64_t e = faces.Index(f[0], f[1], f[2]);
      const double area = faces.area[e];
      if (area == 0.0) continue;
      const int64_t nb = c + step * block_.Stride(d);
      // Normal from this cell towards the neighbour.
      const double sign = static_cast<double>(step);
      const Eigen::Vector3d& nf = faces.normal[e];
      const flow::FaceFrame frame{sign * nf.x(), sign * nf.y(), sign * nf.z(),
                                  sign * faces.grid_speed[e]};
      const double* dun = du_.data() + kVars * nb;
      const double* un = u.data() + kVars * nb;
      double shifted[kVars];
      for (int v = 0; v < kVars; ++v) shifted[v] = un[v] + dun[v];
      flow::Primitive w_nb, w_shift;
      for (int v = 0; v < kVars; ++v) w_nb[v] = w[kVars * nb + v];
      w_shift = gas.ToPrimitive(shifted);
      double f0[kVars], f1[kVars];
      flow::PhysicalFlux(gas, w_nb, frame, f0);
      flow::PhysicalFlux(gas, w_shift, frame, f1);
      const double lambda = residual_.SpectralRadius(d)[e];
      for (int v = 0; v < kVars; ++v) {
        sum[v] += 0.5 * ((f1[v] - f0[v]) * area - lambda * dun[v]);
      }
    }
    double* du = du_.data() + kVars * c;
    const double inv = 1.0 / diagonal_[c];
    if (forward) {
      for (int v = 0; v < kVars; ++v)
        du[v] = (-r_[kVars * c + v] - sum[v]) * inv;
    } else {
      for (int v = 0; v < kVars; ++v) du[v] -= sum[v] * inv;
    }
  }
}

absl::StatusOr<IterationReport> LuSgsSolver::Iterate(
    std::vector<double>& u, double cfl, const PhysicalTimeTerms* physical) {
  IterationReport report;
  ASSIGN_OR_RETURN(report.residual, ResidualNorm(u, physical));
  const int ci = block_.ci(), cj = block_.cj(), ck = block_.ck();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const double lambda = SpectralRadiusSum(residual_, i, j, k);
        double d = lambda * (1.0 / cfl + 0.5);
        if (physical != nullptr) {
          d += physical->a0 * block_.Volume(i, j, k) / physical->dt;
        }
        diagonal_[block_.Cell(i, j, k)] = d;
      }
    }
  }

  // The i-lines plane by plane, each line in order: the same dependencies
  // and the same arithmetic per cell as the lexicographic sweep, so the
  // same bits for any number of threads, and each line streams in memory.
  const int planes = static_cast<int>(plane_start_.size()) - 1;
#pragma omp parallel
  {
    for (int h = 0; h < planes; ++h) {
#pragma omp for schedule(static)
      for (int64_t n = plane_start_[h]; n < plane_start_[h + 1]; ++n) {
        const auto [j, k] = plane_lines_[n];
        for (int i = 0; i < ci; ++i) UpdateCell(i, j, k, u, /*forward=*/true);
      }
    }
    for (int h = planes - 1; h >= 0; --h) {
#pragma omp for schedule(static)
      for (int64_t n = plane_start_[h]; n < plane_start_[h + 1]; ++n) {
        const auto [j, k] = plane_lines_[n];
        for (int i = ci - 1; i >= 0; --i) {
          UpdateCell(i, j, k, u, /*forward=*/false);
        }
      }
    }
  }

#pragma omp parallel for schedule(static)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block_.Cell(i, j, k);
        double* q = u.data() + kVars * c;
        for (int v = 0; v < kVars; ++v) q[v] += du_[kVars * c + v];
      }
    }
  }
  RETURN_IF_ERROR(CheckPositivity(block_, residual_.gas(), u));
  return report;
}

}  // namespace dynderiv::time
