#include "solver/flow/flux_jacobian.h"

#include <cmath>

#include "solver/flow/forward_derivative.h"

namespace dynderiv::flow {

FluxJacobian EulerFluxJacobian(const IdealGas& gas, const Primitive& w,
                               const FaceFrame& f) {
  const double g1 = gas.gamma - 1.0;
  const double u[3] = {w[1], w[2], w[3]};
  const double n[3] = {f.nx, f.ny, f.nz};
  const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  const double q2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double phi2 = 0.5 * g1 * q2;
  // Total enthalpy per unit mass.
  const double h = gas.gamma / g1 * w[4] / w[0] + 0.5 * q2;
  FluxJacobian a = FluxJacobian::Zero();
  for (int j = 0; j < 3; ++j) a(0, 1 + j) = n[j];
  for (int i = 0; i < 3; ++i) {
    a(1 + i, 0) = -u[i] * un + n[i] * phi2;
    for (int j = 0; j < 3; ++j) {
      a(1 + i, 1 + j) = u[i] * n[j] - g1 * n[i] * u[j] + (i == j ? un : 0.0);
    }
    a(1 + i, 4) = g1 * n[i];
  }
  a(4, 0) = un * (phi2 - h);
  for (int j = 0; j < 3; ++j) a(4, 1 + j) = h * n[j] - g1 * u[j] * un;
  a(4, 4) = gas.gamma * un;
  a.diagonal().array() -= f.grid_speed;
  return a;
}

FluxJacobian AbsoluteFluxJacobian(const IdealGas& gas, const Primitive& w,
                                  const FaceFrame& f, double entropy_fix,
                                  bool fix_linear_waves) {
  const double g = gas.gamma;
  const double rho = w[0], u = w[1], v = w[2], wz = w[3];
  const double q2 = u * u + v * v + wz * wz;
  const double c2 = g * w[4] / rho;
  const double c = std::sqrt(c2);
  const double h = c2 / (g - 1.0) + 0.5 * q2;
  const double un = u * f.nx + v * f.ny + wz * f.nz;
  const auto [l1, l4, l5] =
      HartenModuli(un - f.grid_speed, c, entropy_fix, fix_linear_waves);
  const WaveState state{rho, u, v, wz, q2, h, c, c2, un};
  FluxJacobian out;
  // Column j is |A| applied to the unit change of U_j, through the change
  // of the primitive state it makes.
  for (int j = 0; j < 5; ++j) {
    double du[5] = {0, 0, 0, 0, 0};
    du[j] = 1.0;
    const double dr = du[0];
    const Primitive dw{
        dr, (du[1] - u * dr) / rho, (du[2] - v * dr) / rho,
        (du[3] - wz * dr) / rho,
        (g - 1.0) *
            (du[4] - (u * du[1] + v * du[2] + wz * du[3]) + 0.5 * q2 * dr)};
    double column[5];
    RoeDissipation(state, f, l1, l4, l5, dw, column);
    for (int i = 0; i < 5; ++i) out(i, j) = column[i];
  }
  return out;
}

SplitJacobians SplitFluxJacobians(const IdealGas& gas, const Primitive& w,
                                  const FaceFrame& face, double entropy_fix) {
  const FluxJacobian a = EulerFluxJacobian(gas, w, face);
  const FluxJacobian abs = AbsoluteFluxJacobian(gas, w, face, entropy_fix);
  return {0.5 * (a + abs), 0.5 * (a - abs)};
}

FluxJacobian StegerWarmingJacobian(const IdealGas& gas, const Primitive& w,
                                   const FaceFrame& face, double sign) {
  using D = Dual<5>;
  const Conservative q = gas.ToConservative(w);
  D u[5];
  for (int m = 0; m < 5; ++m) u[m] = D::Variable(q[m], m);
  const D rho = u[0];
  const D vx = u[1] / rho, vy = u[2] / rho, vz = u[3] / rho;
  const D p =
      (gas.gamma - 1.0) * (u[4] - 0.5 * (u[1] * vx + u[2] * vy + u[3] * vz));
  const D primitive[5] = {rho, vx, vy, vz, p};
  D f[5];
  StegerWarmingFluxOf(gas.gamma, primitive, face, sign, f);
  FluxJacobian out;
  for (int v = 0; v < 5; ++v) {
    for (int m = 0; m < 5; ++m) out(v, m) = f[v].d[m];
  }
  return out;
}

}  // namespace dynderiv::flow
