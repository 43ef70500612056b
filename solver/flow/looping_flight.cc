#include "solver/flow/looping_flight.h"

namespace dynderiv::flow {

void AddLoopingFlightSource(const FlowBlock& block,
                            const std::vector<double>& w,
                            const LoopingFlight& looping,
                            std::vector<double>& r) {
  const Eigen::Vector3d omega = looping.angular_velocity;
  const Eigen::Vector3d v_inf = looping.freestream_velocity;
  const Eigen::Vector3d omega_cross_v = omega.cross(v_inf);
  const int ci = block.ci(), cj = block.cj(), ck = block.ck();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ck; ++k) {
    for (int j = 0; j < cj; ++j) {
      for (int i = 0; i < ci; ++i) {
        const int64_t c = block.Cell(i, j, k);
        const double* p = w.data() + kVars * c;
        const double rho_v = p[0] * block.Volume(i, j, k);
        const Eigen::Vector3d u(p[1], p[2], p[3]);
        const Eigen::Vector3d momentum = -rho_v * omega.cross(u - v_inf);
        const double energy = rho_v * u.dot(omega_cross_v);
        double* out = r.data() + kVars * c;
        out[1] -= momentum.x();
        out[2] -= momentum.y();
        out[3] -= momentum.z();
        out[4] -= energy;
      }
    }
  }
}

}  // namespace dynderiv::flow
