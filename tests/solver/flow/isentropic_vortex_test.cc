// Verification rung 3: the order of accuracy. An isentropic vortex (Yee,
// Sandham & Djomehri, J. Comput. Phys. 150, 1999) convects through a
// periodic square; space and time are refined together (Δt ∝ h), so a
// scheme second order in both shows an observed order of 2. Static grid
// and a grid translating back and forth; unlimited reconstruction (limiters
// clip the vortex core and lower the order, as they should).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/flow/flow_block.h"
#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/grid/block_interface.h"
#include "solver/grid/block_split.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/lu_sgs.h"
#include "solver/time/solver_registry.h"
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

// The vortex on the periodic square cut into four blocks across both
// periodic directions (the seams become interfaces a period apart), two of
// them turned (i and k swapped and reversed), moving: it convects through
// the turned interfaces as through the single block. Inner iterations
// converge 10 orders on both, so the densities agree to about that.
std::vector<double> VortexDensities(const grid::StructuredGrid& grid,
                                    std::vector<Eigen::Vector3d>* centres) {
  const IdealGas gas{kGamma};
  SchemeOptions scheme;
  scheme.flux = SchemeOptions::Flux::kRoe;
  scheme.entropy_fix = 0.1;
  scheme.limiter = SchemeOptions::Limiter::kNone;
  const Primitive inf = FreestreamState(1.0 / std::sqrt(kGamma), kGamma, 0, 0);
  MultiBlockFlow flow(grid, Eigen::Vector3d::Zero(), gas, scheme, inf);
  time::InnerSolverOptions options;
  options.method = time::InnerSolverOptions::Method::kLuSgs;
  auto solver = time::MakePseudoTimeSolver(options, flow);
  std::vector<double> u = flow.UniformState(gas.ToConservative(inf));
  for (int b = 0; b < flow.size(); ++b) {
    const FlowBlock& block = flow.block(b);
    for (int k = 0; k < block.ck(); ++k) {
      for (int i = 0; i < block.ci(); ++i) {
        const Eigen::Vector3d& x = block.CentreReference(i, 0, k);
        const Conservative q = gas.ToConservative(VortexAt(x.x(), x.y(), 0.0));
        for (int m = 0; m < kVars; ++m) {
          u[flow.Offset(b) + kVars * block.Cell(i, 0, k) + m] = q[m];
        }
      }
    }
  }
  time::PseudoTimeControls inner;
  inner.cfl = 20.0;
  inner.max_iterations = 400;
  inner.residual_drop = 10.0;
  time::DualTimeStepper stepper(*solver, inner, /*extrapolate_start=*/true);
  const double dt = 0.25;
  for (int s = 1; s <= 8; ++s) {
    flow.SetPose(Translating(s * dt, true));
    auto report = stepper.Step(u, dt);
    EXPECT_TRUE(report.ok() && report->converged) << s;
  }
  std::vector<double> density;
  for (int b = 0; b < flow.size(); ++b) {
    const FlowBlock& block = flow.block(b);
    for (int k = 0; k < block.ck(); ++k) {
      for (int i = 0; i < block.ci(); ++i) {
        density.push_back(u[flow.Offset(b) + kVars * block.Cell(i, 0, k)]);
        centres->push_back(block.CentreReference(i, 0, k));
      }
    }
  }
  return density;
}

TEST(IsentropicVortexTest, TurnedInterfacesAreInvisible) {
  const grid::StructuredGrid single = testing::PeriodicSquare(32);
  grid::StructuredGrid split = *grid::SplitBlock(single, 0, 0, 14);
  split = *grid::SplitBlock(split, 0, 2, 18);
  split = *grid::SplitBlock(split, 1, 2, 10);
  split = *grid::ReindexBlock(split, 1, {3, 2, -1});
  split = *grid::ReindexBlock(split, 3, {-3, 2, 1});
  ASSERT_EQ(split.blocks.size(), 4u);
  for (grid::BlockInterface& c : split.interfaces) {
    ASSERT_TRUE(grid::CheckInterface(split, "interface", c).ok());
  }
  std::vector<Eigen::Vector3d> at_one, at_four;
  const std::vector<double> one = VortexDensities(single, &at_one);
  const std::vector<double> four = VortexDensities(split, &at_four);
  ASSERT_EQ(one.size(), four.size());
  double worst = 0.0, disturbance = 0.0;
  for (size_t n = 0; n < four.size(); ++n) {
    size_t best = 0;
    for (size_t m = 1; m < at_one.size(); ++m) {
      if ((at_one[m] - at_four[n]).norm() <
          (at_one[best] - at_four[n]).norm()) {
        best = m;
      }
    }
    ASSERT_LT((at_one[best] - at_four[n]).norm(), 1e-12);
    worst = std::max(worst, std::abs(four[n] - one[best]));
    disturbance = std::max(disturbance, std::abs(1.0 - one[best]));
  }
  std::printf("vortex: density disturbance %.3f, split grid off by %.2e\n",
              disturbance, worst);
  EXPECT_GT(disturbance, 0.1);  // the vortex is there
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace dynderiv::flow
