// The implicit operator's 5×5 blocks against the fluxes they linearize:
// A against central differences of the Euler flux, A± against those of
// Steger–Warming where no eigenvalue changes sign, and against the
// derivatives of Roe's flux with respect to each side at equal states.
#include "solver/flow/flux_jacobian.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>

namespace dynderiv::flow {
namespace {

const IdealGas kGas{};

FaceFrame Face(double grid_speed) {
  FaceFrame f;
  const double n[3] = {0.6, -0.48, 0.64};  // unit
  f.nx = n[0];
  f.ny = n[1];
  f.nz = n[2];
  f.grid_speed = grid_speed;
  return f;
}

// A state with normal Mach number `mn` on Face(0) (the normal velocity is
// mn·a, plus a tangential part).
Primitive State(double mn) {
  const double rho = 1.3, p = 0.9;
  const double c = std::sqrt(kGas.gamma * p / rho);
  const FaceFrame f = Face(0.0);
  const double t[3] = {0.8, 0.6, -0.3};  // not normal to the face
  Primitive w{rho, mn * c * f.nx + 0.2 * t[0], mn * c * f.ny + 0.2 * t[1],
              mn * c * f.nz + 0.2 * t[2], p};
  return w;
}

// ∂flux/∂U by central differences in the conservative variables.
FluxJacobian Differentiate(
    const Primitive& w,
    const std::function<void(const Primitive&, double*)>& flux) {
  const Conservative u0 = kGas.ToConservative(w);
  FluxJacobian jac;
  for (int j = 0; j < 5; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(u0[j]));
    Conservative up = u0, um = u0;
    up[j] += h;
    um[j] -= h;
    double fp[5], fm[5];
    flux(kGas.ToPrimitive(up.data()), fp);
    flux(kGas.ToPrimitive(um.data()), fm);
    for (int i = 0; i < 5; ++i) jac(i, j) = (fp[i] - fm[i]) / (2 * h);
  }
  return jac;
}

double RelativeError(const FluxJacobian& a, const FluxJacobian& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST(FluxJacobianTest, EulerJacobianOfAMovingFace) {
  for (double grid_speed : {0.0, 0.37, -1.2}) {
    const FaceFrame f = Face(grid_speed);
    const Primitive w = State(0.4);
    const FluxJacobian fd =
        Differentiate(w, [&](const Primitive& s, double* out) {
          PhysicalFlux(kGas, s, f, out);
        });
    EXPECT_LT(RelativeError(EulerFluxJacobian(kGas, w, f), fd), 1e-8)
        << "grid speed " << grid_speed;
  }
}

TEST(FluxJacobianTest, SplitJacobiansAddUpAndUpwind) {
  const FaceFrame f = Face(0.25);
  const Primitive w = State(0.3);
  const SplitJacobians s = SplitFluxJacobians(kGas, w, f, 0.0);
  EXPECT_LT(RelativeError(s.plus + s.minus, EulerFluxJacobian(kGas, w, f)),
            1e-13);
  // A⁺ carries the right-running waves only, A⁻ the left-running ones.
  const Eigen::EigenSolver<FluxJacobian> plus(s.plus), minus(s.minus);
  for (int k = 0; k < 5; ++k) {
    EXPECT_GT(plus.eigenvalues()[k].real(), -1e-10);
    EXPECT_LT(minus.eigenvalues()[k].real(), 1e-10);
    EXPECT_NEAR(plus.eigenvalues()[k].imag(), 0.0, 1e-10);
  }
}

// Supersonic through the face (every eigenvalue of one sign), A± are the
// exact derivatives of the Steger–Warming split fluxes. (Subsonic, F±
// also carry the derivatives of the split eigenvalues, which the
// frozen-eigenvalue A± leave out.)
TEST(FluxJacobianTest, StegerWarmingDerivativesWhenSupersonic) {
  for (double mn : {1.6, -1.6}) {
    const FaceFrame f = Face(0.0);
    const Primitive w = State(mn);
    const SplitJacobians s = SplitFluxJacobians(kGas, w, f, 0.0);
    for (double sign : {+1.0, -1.0}) {
      const FluxJacobian fd =
          Differentiate(w, [&](const Primitive& x, double* out) {
            StegerWarmingFlux(kGas, x, f, sign, out);
          });
      EXPECT_LT(RelativeError(sign > 0 ? s.plus : s.minus, fd), 1e-7)
          << "Mn " << mn << " sign " << sign;
    }
    // One side carries everything.
    EXPECT_LT((mn > 0 ? s.minus : s.plus).norm(), 1e-12) << "Mn " << mn;
  }
}

// At equal states Roe's flux has ∂F/∂U_L = A⁺ and ∂F/∂U_R = A⁻ (the
// derivatives of the averaged matrix multiply a zero jump).
TEST(FluxJacobianTest, RoeDerivativesAtEqualStates) {
  for (double mn : {0.3, -0.7, 1.4}) {
    for (double grid_speed : {0.0, 0.4}) {
      const FaceFrame f = Face(grid_speed);
      const Primitive w = State(mn);
      const SplitJacobians s = SplitFluxJacobians(kGas, w, f, 0.0);
      const FluxJacobian left =
          Differentiate(w, [&](const Primitive& x, double* out) {
            RoeFlux(kGas, x, w, f, 0.0, out);
          });
      const FluxJacobian right =
          Differentiate(w, [&](const Primitive& x, double* out) {
            RoeFlux(kGas, w, x, f, 0.0, out);
          });
      EXPECT_LT(RelativeError(s.plus, left), 1e-7)
          << "Mn " << mn << " grid speed " << grid_speed;
      EXPECT_LT(RelativeError(s.minus, right), 1e-7)
          << "Mn " << mn << " grid speed " << grid_speed;
    }
  }
}

// Harten's fix keeps |A| positive definite near a sonic point, as in the
// flux: the smallest eigenvalue of |A| is the fixed one, not 0.
TEST(FluxJacobianTest, EntropyFixBoundsTheSmallestEigenvalue) {
  const Primitive w = State(1.0);  // Θ − a = 0 on Face(0)
  const FaceFrame f = Face(0.0);
  const double c = std::sqrt(kGas.gamma * w[4] / w[0]);
  const double theta = w[1] * f.nx + w[2] * f.ny + w[3] * f.nz;
  const double delta = 0.1 * (std::abs(theta) + c);
  const Eigen::EigenSolver<FluxJacobian> abs(
      AbsoluteFluxJacobian(kGas, w, f, 0.1));
  double smallest = INFINITY;
  for (int k = 0; k < 5; ++k) {
    smallest = std::min(smallest, abs.eigenvalues()[k].real());
  }
  const double lambda = theta - c;
  EXPECT_NEAR(smallest, 0.5 * (lambda * lambda + delta * delta) / delta, 1e-9);
}

TEST(FluxJacobianTest, StegerWarmingSplitDerivativesAtAnyMach) {
  // Subsonic, both sides of a stagnant face and supersonic: the exact
  // derivative of each split flux, and the two add up to A.
  for (double mn : {-1.7, -0.4, 0.05, 0.6, 2.3}) {
    const Primitive w = State(mn);
    const FaceFrame f = Face(0.15);
    for (double sign : {1.0, -1.0}) {
      const FluxJacobian fd =
          Differentiate(w, [&](const Primitive& s, double* out) {
            StegerWarmingFlux(kGas, s, f, sign, out);
          });
      EXPECT_LT(RelativeError(StegerWarmingJacobian(kGas, w, f, sign), fd),
                1e-7)
          << "Mn " << mn << " sign " << sign;
    }
    EXPECT_LT(RelativeError(StegerWarmingJacobian(kGas, w, f, 1.0) +
                                StegerWarmingJacobian(kGas, w, f, -1.0),
                            EulerFluxJacobian(kGas, w, f)),
              1e-13)
        << "Mn " << mn;
  }
}

}  // namespace
}  // namespace dynderiv::flow
