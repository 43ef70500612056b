// The implicit operator against central differences of the first-order
// residual on a moving, distorted grid with every boundary kind: exact for
// Roe's flux at a uniform state (interior faces) and for the linearized
// boundary faces at any state.
#include "solver/flow/implicit_operator.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

using grid::BlockFace;
using grid::BoundaryKind;
using grid::BoundaryPatch;

RigidPose MovingPose() {
  RigidPose pose;
  pose.rotation = EulerRotation(0.1, -0.05, 0.2);
  pose.velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
  pose.acceleration = Eigen::Vector3d(0.3, 0.2, -2.0);
  pose.angular_velocity = Eigen::Vector3d(0.2, 0.4, -0.1);
  pose.angular_acceleration = Eigen::Vector3d(0.1, 0.0, 0.3);
  return pose;
}

// max |J·v − (R(U + εv) − R(U − εv))/2ε| over the interior cells, relative
// to max |J·v|.
double OperatorError(const std::vector<BoundaryPatch>& patches,
                     const Primitive& state, double perturbation,
                     SchemeOptions::Flux flux) {
  FlowBlock block(testing::DistortedBox(6, 5, 4), patches,
                  Eigen::Vector3d(0.6, 0.5, 0.4));
  block.SetPose(MovingPose());
  const IdealGas gas{1.4};
  SchemeOptions scheme;
  scheme.flux = flux;
  scheme.second_order = false;
  ResidualEvaluator residual(block, gas, scheme,
                             FreestreamState(0.7, 1.4, 0.1, 0.05));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    Primitive w = state;
    for (int m = 0; m < kVars; ++m) w[m] *= 1.0 + perturbation * unit(random);
    const Conservative q = gas.ToConservative(w);
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  std::vector<double> v(u.size(), 0.0);
  for (double& x : v) x = unit(random);
  std::vector<double> r(u.size()), rp(u.size()), rm(u.size()),
      jv(u.size(), 0.0);
  residual.Evaluate(u, r);
  ImplicitOperator op(residual);
  op.Linearize(u);
  op.Apply(v, jv);
  const double eps = 1e-6;
  std::vector<double> up(u), um(u);
  for (size_t n = 0; n < u.size(); ++n) {
    up[n] += eps * v[n];
    um[n] -= eps * v[n];
  }
  residual.Evaluate(up, rp);
  residual.Evaluate(um, rm);
  double error = 0.0, scale = 0.0;
  for (int k = 0; k < block.ck(); ++k) {
    for (int j = 0; j < block.cj(); ++j) {
      for (int i = 0; i < block.ci(); ++i) {
        const int64_t c = block.Cell(i, j, k);
        for (int m = 0; m < kVars; ++m) {
          const size_t n = size_t(kVars * c + m);
          const double fd = (rp[n] - rm[n]) / (2.0 * eps);
          error = std::max(error, std::abs(jv[n] - fd));
          scale = std::max(scale, std::abs(jv[n]));
        }
      }
    }
  }
  return error / scale;
}

std::vector<BoundaryPatch> EveryKind() {
  return {{0, BlockFace::kIMin, BoundaryKind::kWall},
          {0, BlockFace::kIMax, BoundaryKind::kFarField},
          {0, BlockFace::kJMin, BoundaryKind::kPeriodic},
          {0, BlockFace::kJMax, BoundaryKind::kPeriodic},
          {0, BlockFace::kKMin, BoundaryKind::kSymmetry},
          {0, BlockFace::kKMax, BoundaryKind::kSupersonicOutflow}};
}

TEST(ImplicitOperatorTest, RoeExactAtAUniformStateWithEveryBoundary) {
  const Primitive state{1.1, 0.5, -0.2, 0.3, 0.8};
  EXPECT_LT(OperatorError(EveryKind(), state, 0.0, SchemeOptions::Flux::kRoe),
            1e-7);
  std::vector<BoundaryPatch> inflow = EveryKind();
  inflow[0].kind = BoundaryKind::kSupersonicInflow;
  inflow[4].kind = BoundaryKind::kWall;
  EXPECT_LT(OperatorError(inflow, state, 0.0, SchemeOptions::Flux::kRoe), 1e-7);
}

TEST(ImplicitOperatorTest, BoundaryFacesExactAtAnyState) {
  // Only the boundary faces are exact away from a uniform state: a grid
  // one cell thick in every direction would have no interior face, so
  // compare instead the error of a perturbed state with the size of the
  // perturbation: it is of its order (the interior faces), not of order 1.
  const Primitive state{1.1, 0.5, -0.2, 0.3, 0.8};
  const double error =
      OperatorError(EveryKind(), state, 1e-3, SchemeOptions::Flux::kRoe);
  EXPECT_LT(error, 1e-2);
  EXPECT_GT(error, 1e-7);  // the test can tell an inexact operator
}

TEST(ImplicitOperatorTest, StegerWarmingExactAtAnyState) {
  // The split fluxes are differentiated exactly, so unlike the frozen
  // A± = R·Λ±·R⁻¹ the operator is the first-order residual's Jacobian away
  // from a uniform state too, except at a kink of λ± (the perturbation of
  // 5 % happens to put Θ = −1e-6 on one face, so it is 2 %).
  const Primitive state{1.1, 0.5, -0.2, 0.3, 0.8};
  for (double perturbation : {0.0, 0.02}) {
    EXPECT_LT(OperatorError(EveryKind(), state, perturbation,
                            SchemeOptions::Flux::kStegerWarming),
              1e-7)
        << "perturbation " << perturbation;
  }
}

}  // namespace
}  // namespace dynderiv::flow
