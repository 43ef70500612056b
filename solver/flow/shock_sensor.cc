#include "solver/flow/shock_sensor.h"

#include <algorithm>
#include <cmath>

namespace dynderiv::flow {
namespace {

// 0 below 0, 1 above 1, 3t² − 2t³ between: C¹, for Newton's sake.
double Smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

void ShockSensor::Evaluate(const FlowBlock& block, const std::vector<double>& w,
                           std::vector<double>& weight) {
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
  const int64_t stride[3] = {block.Stride(0), block.Stride(1), block.Stride(2)};
  const double* wp = w.data();
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        const double* w0 = wp + kVars * c;
        double nu2 = 0.0, outflow = 0.0;
        Eigen::Vector3d thrust = Eigen::Vector3d::Zero();  // ∮ p n dA
        for (int d = 0; d < 3; ++d) {
          const double* lo = w0 - kVars * stride[d];
          const double* hi = w0 + kVars * stride[d];
          const double nu =
              (hi[4] - 2.0 * w0[4] + lo[4]) / (hi[4] + 2.0 * w0[4] + lo[4]);
          nu2 += nu * nu;
          // ∮ u·n dA with the faces' mean velocities.
          const FaceSet& faces = block.Faces(d);
          int up[3] = {i, j, k};
          ++up[d];
          const int64_t f0 = faces.Index(i, j, k);
          const int64_t f1 = faces.Index(up[0], up[1], up[2]);
          const Eigen::Vector3d u0(w0[1], w0[2], w0[3]);
          const Eigen::Vector3d ul(lo[1], lo[2], lo[3]),
              uh(hi[1], hi[2], hi[3]);
          outflow += 0.5 * ((u0 + uh).dot(faces.normal[f1]) * faces.area[f1] -
                            (u0 + ul).dot(faces.normal[f0]) * faces.area[f0]);
          thrust += 0.5 * ((w0[4] + hi[4]) * faces.area[f1] * faces.normal[f1] -
                           (w0[4] + lo[4]) * faces.area[f0] * faces.normal[f0]);
        }
        const double volume = block.Volume(i, j, k);
        // −(∇·u)·h/√(p/ρ): the compression across the cell, in units of
        // the sound speed over √γ.
        const double h = std::cbrt(volume);
        const double compression =
            -outflow / (h * h) / std::sqrt(w0[4] / w0[0]);
        double* out = weight.data() + kFields * c;
        out[0] = Smoothstep((std::sqrt(nu2) - kOnset) / (kFull - kOnset)) *
                 Smoothstep(compression / kCompression);
        // ∇p·h/p: the pressure's relative change across the cell.
        const Eigen::Vector3d g = thrust / (volume * w0[4]) * h;
        out[1] = g.x();
        out[2] = g.y();
        out[3] = g.z();
      }
    }
  }
  for (const auto& [ghost, partner] : block.periodic_partners()) {
    std::copy_n(weight.data() + kFields * partner, kFields,
                weight.data() + kFields * ghost);
  }
}

}  // namespace dynderiv::flow
