// Roe's flux across a shear layer aligned with a face: the entropy fix on
// the linear waves adds a viscosity δ·ρ·Δu/2 there, the acoustic-only fix
// (the viscous models' choice) none.
#include "solver/flow/euler_flux.h"

#include <gtest/gtest.h>

#include "solver/flow/flux_jacobian.h"

namespace dynderiv::flow {
namespace {

TEST(EulerFluxTest, AcousticOnlyEntropyFixLeavesAShearLayerAlone) {
  const IdealGas gas{1.4};
  // Face normal z, no normal velocity; u jumps from 0.2 to 0.6.
  const Primitive left = {1.0, 0.2, 0.0, 0.0, 1.0};
  const Primitive right = {1.0, 0.6, 0.0, 0.0, 1.0};
  const FaceFrame face{0.0, 0.0, 1.0, 0.0};
  double all[5], acoustic[5];
  RoeFlux(gas, left, right, face, 0.1, all, true);
  RoeFlux(gas, left, right, face, 0.1, acoustic, false);
  // Harten's modulus at λ = 0 is δ/2, δ = 0.1·ã (Roe's average sound
  // speed): −½·(δ/2)·ρ̃·Δu.
  const WaveState s = RoeAverage(gas, left, right, face);
  EXPECT_NEAR(all[1], -0.5 * (0.05 * s.c) * s.rho * 0.4, 1e-14);
  EXPECT_NEAR(acoustic[1], 0.0, 1e-15);
  // The pressure flux is the same: the acoustic waves carry it.
  EXPECT_NEAR(all[3], acoustic[3], 1e-14);
  // The operator's |Â| follows the flux: Roe's flux is ½(F_L + F_R) −
  // ½|Â|ΔU at Roe's average, so the two fixes differ by ½ΔA·ΔU.
  const Primitive average{s.rho, s.u, s.v, s.w, s.rho * s.c2 / gas.gamma};
  const FluxJacobian delta =
      AbsoluteFluxJacobian(gas, average, face, 0.1, true) -
      AbsoluteFluxJacobian(gas, average, face, 0.1, false);
  const Conservative ql = gas.ToConservative(left);
  const Conservative qr = gas.ToConservative(right);
  Eigen::Matrix<double, 5, 1> dq;
  for (int m = 0; m < 5; ++m) dq[m] = qr[m] - ql[m];
  const Eigen::Matrix<double, 5, 1> expected = -0.5 * delta * dq;
  for (int m = 0; m < 5; ++m) {
    EXPECT_NEAR(all[m] - acoustic[m], expected[m], 1e-13) << m;
  }
}

}  // namespace
}  // namespace dynderiv::flow
