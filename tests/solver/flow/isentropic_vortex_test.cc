// Verification rung 3: the order of accuracy. An isentropic vortex (Yee,
// Sandham & Djomehri, J. Comput. Phys. 150, 1999) convects through a
// periodic square; space and time are refined together (Δt ∝ h), so a
// scheme second order in both shows an observed order of 2. Static grid
// and a grid translating back and forth; unlimited reconstruction (limiters
// clip the vortex core and lower the order, as they should).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/lu_sgs.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

constexpr double kGamma = 1.4;
constexpr double kStrength = 5.0;
constexpr double kEndTime = 2.0;

// Freestream units with p∞ = ρ∞ = 1 at |V∞| = 1: M∞ = 1/√γ.
Primitive VortexAt(double x, double y, double t) {
  // The periodic image of the centre nearest the point.
  double dx = std::remainder(x - t, 10.0), dy = std::remainder(y, 10.0);
  const double r2 = dx * dx + dy * dy;
  const double e = std::exp(0.5 * (1.0 - r2));
  const double du = -kStrength / (2 * M_PI) * dy * e;
  const double dv = kStrength / (2 * M_PI) * dx * e;
  const double temperature = 1.0 - (kGamma - 1) * kStrength * kStrength /
                                       (8 * kGamma * M_PI * M_PI) * e * e;
  const double rho = std::pow(temperature, 1.0 / (kGamma - 1));
  return {rho, 1.0 + du, dv, 0.0, rho * temperature};
}

RigidPose Translating(double t, bool moving) {
  RigidPose pose;
  if (!moving) return pose;
  const double w = 2.0 * M_PI / kEndTime;
  pose.pivot =
      Eigen::Vector3d(0.4 * std::sin(w * t), 0.3 * std::sin(w * t), 0.0);
  pose.velocity = Eigen::Vector3d(0.4 * w * std::cos(w * t),
                                  0.3 * w * std::cos(w * t), 0.0);
  return pose;
}

// L2 density error at t = kEndTime on an n × n grid.
double DensityError(int n, bool moving, SchemeOptions::Flux flux) {
  const grid::StructuredGrid grid = testing::PeriodicSquare(n);
  FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const IdealGas gas{kGamma};
  SchemeOptions scheme;
  scheme.entropy_fix = 0.1;  // Harten's δ for Roe (the case default)
  scheme.flux = flux;
  scheme.limiter = SchemeOptions::Limiter::kNone;
  const Primitive inf = FreestreamState(1.0 / std::sqrt(kGamma), kGamma, 0, 0);
  ResidualEvaluator residual(block, gas, scheme, inf);
  time::LuSgsSolver lusgs(residual);
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    const Conservative q = gas.ToConservative(inf);
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  for (int k = 0; k < block.ck(); ++k) {
    for (int i = 0; i < block.ci(); ++i) {
      const Eigen::Vector3d& x = block.CentreReference(i, 0, k);
      const Conservative q = gas.ToConservative(VortexAt(x.x(), x.y(), 0.0));
      for (int m = 0; m < kVars; ++m) u[kVars * block.Cell(i, 0, k) + m] = q[m];
    }
  }
  time::PseudoTimeControls inner;
  inner.cfl = 20.0;
  inner.cfl_ramp_iterations = 0;
  inner.max_iterations = 40;
  inner.residual_drop = 5.0;
  time::DualTimeStepper stepper(lusgs, inner, /*extrapolate_start=*/true);
  const int steps = n / 2;  // Δt = 0.4·h
  const double dt = kEndTime / steps;
  for (int s = 1; s <= steps; ++s) {
    block.SetPose(Translating(s * dt, moving));
    auto report = stepper.Step(u, dt);
    EXPECT_TRUE(report.ok()) << report.status();
    if (!report.ok()) return 1.0;
  }
  double sum = 0.0;
  for (int k = 0; k < block.ck(); ++k) {
    for (int i = 0; i < block.ci(); ++i) {
      const Eigen::Vector3d x = block.Position(block.CentreReference(i, 0, k));
      const double exact = VortexAt(x.x(), x.y(), kEndTime)[0];
      const double e = u[kVars * block.Cell(i, 0, k)] - exact;
      sum += e * e;
    }
  }
  return std::sqrt(sum / double(block.ci() * block.ck()));
}

struct Case {
  bool moving;
  SchemeOptions::Flux flux;
};

class IsentropicVortexTest : public ::testing::TestWithParam<Case> {};

TEST_P(IsentropicVortexTest, SecondOrderInSpaceAndTime) {
  const int sizes[3] = {24, 48, 96};
  double error[3];
  for (int l = 0; l < 3; ++l) {
    error[l] = DensityError(sizes[l], GetParam().moving, GetParam().flux);
  }
  const double order1 = std::log2(error[0] / error[1]);
  const double order2 = std::log2(error[1] / error[2]);
  std::printf("L2 density errors %.3e %.3e %.3e, observed orders %.2f %.2f\n",
              error[0], error[1], error[2], order1, order2);
  EXPECT_NEAR(order2, 2.0, 0.2);
  EXPECT_GT(order1, 1.6);
}

INSTANTIATE_TEST_SUITE_P(
    StaticAndMoving, IsentropicVortexTest,
    ::testing::Values(Case{false, SchemeOptions::Flux::kStegerWarming},
                      Case{true, SchemeOptions::Flux::kStegerWarming},
                      Case{false, SchemeOptions::Flux::kRoe},
                      Case{true, SchemeOptions::Flux::kRoe}));

}  // namespace
}  // namespace dynderiv::flow
