#ifndef DYNDERIV_SOLVER_FLOW_FACE_FLUX_H_
#define DYNDERIV_SOLVER_FLOW_FACE_FLUX_H_

#include <Eigen/Core>

#include "solver/flow/euler_flux.h"
#include "solver/flow/flux_scheme.h"
#include "solver/flow/ideal_gas.h"

namespace dynderiv::flow {

// The chosen scheme's numerical flux F·n̂·A through a face from the states
// either side of it (reconstructed or not): one definition for the
// residual and for the implicit operator's boundary linearization.
inline void SchemeFlux(const IdealGas& gas, const SchemeOptions& scheme,
                       const Primitive& left, const Primitive& right,
                       const FaceFrame& frame, double area, double* f) {
  if (scheme.flux == SchemeOptions::Flux::kStegerWarming) {
    double fp[5], fm[5];
    StegerWarmingFlux(gas, left, frame, 1.0, fp);
    StegerWarmingFlux(gas, right, frame, -1.0, fm);
    for (int m = 0; m < 5; ++m) f[m] = (fp[m] + fm[m]) * area;
  } else {
    RoeFlux(gas, left, right, frame, scheme.entropy_fix, f,
            scheme.fix_linear_waves);
    for (int m = 0; m < 5; ++m) f[m] *= area;
  }
}

// Blends Rusanov's flux into the scheme's flux `f` (× area) of the same
// states with `weight` (ShockSensor::FaceWeight): f + w·(F_Rusanov·A − f).
inline void BlendRusanovFlux(const IdealGas& gas, const Primitive& left,
                             const Primitive& right, const FaceFrame& frame,
                             double area, double weight, double* f) {
  if (weight <= 0.0) return;
  double h[5];
  RusanovFlux(gas, left, right, frame, RoeAverage(gas, left, right, frame), h);
  for (int m = 0; m < 5; ++m) f[m] += weight * (h[m] * area - f[m]);
}

// Makes a wall face's flux `f` (× area) exactly impermeable: only the
// pressure the scheme computed (the normal momentum flux, Riemann-solver
// compression included) is kept, and the work it does on the moving face.
// Returns that pressure.
inline double ImpermeableWallFlux(const Eigen::Vector3d& n, double grid_speed,
                                  double area, double* f) {
  const double pw = (f[1] * n.x() + f[2] * n.y() + f[3] * n.z()) / area;
  f[0] = 0.0;
  f[1] = pw * n.x() * area;
  f[2] = pw * n.y() * area;
  f[3] = pw * n.z() * area;
  f[4] = pw * grid_speed * area;
  return pw;
}

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_FACE_FLUX_H_
