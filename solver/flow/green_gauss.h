#ifndef DYNDERIV_SOLVER_FLOW_GREEN_GAUSS_H_
#define DYNDERIV_SOLVER_FLOW_GREEN_GAUSS_H_

#include <Eigen/Core>
#include <cstdint>

#include "solver/flow/flow_block.h"

namespace dynderiv::flow {

// Green–Gauss gradients of N cell fields in every interior cell: ∇φ =
// (1/V)·Σ_faces φ_f·n·A with φ_f the mean of the two cells (ghosts filled),
// the current normals, so on a moving grid the gradients are in inertial
// axes. `value(c, phi)` writes the N fields of stored cell c; `grad` gets
// 3N doubles per stored cell (the interior's written), field by field.
template <int N, typename Value>
void GreenGaussGradients(const FlowBlock& block, const Value& value,
                         double* grad) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        double phi[N];
        value(c, phi);
        double g[3 * N] = {};
        for (int d = 0; d < 3; ++d) {
          const FaceSet& faces = block.Faces(d);
          const int64_t s = block.Stride(d);
          const auto [down, up] = block.CellFaces(d, i, j, k);
          double pu[N], pd[N];
          value(c + s, pu);
          value(c - s, pd);
          const Eigen::Vector3d su = faces.area[up] * faces.normal[up];
          const Eigen::Vector3d sd = faces.area[down] * faces.normal[down];
          for (int m = 0; m < N; ++m) {
            const double fu = 0.5 * (phi[m] + pu[m]);
            const double fd = 0.5 * (phi[m] + pd[m]);
            for (int x = 0; x < 3; ++x) {
              g[3 * m + x] += fu * su[x] - fd * sd[x];
            }
          }
        }
        const double inv_v = 1.0 / block.Volume(i, j, k);
        for (int m = 0; m < 3 * N; ++m) grad[3 * N * c + m] = g[m] * inv_v;
      }
    }
  }
}

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_GREEN_GAUSS_H_
