// Verification on a moving grid: Stokes' second problem, the flow above a
// plate oscillating in its own plane, u_w = U·cos ωt. The grid moves with
// the plate (a rigid translation), so the no-slip velocity comes from the
// pose alone. Against the periodic solution for constant viscosity (Stokes
// 1851; Schlichting & Gersten, Boundary-Layer Theory, 8th ed., eq. 5.80)
//   u = U·e^{−ηy}·cos(ωt − ηy),  η = √(ω/(2ν)),  ν = μ/(ρ·Re),
// started from it at t = 0 and advanced two periods in dual time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/dual_time_stepper.h"
#include "solver/time/line_implicit_solver.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

constexpr double kGamma = 1.4;
// Sound speed 1/M = 5 against U = 1, and the plate isothermal: the heating
// and the density changes stay below 1 % of the state. (At M = 0.02 the
// error grows, 2.6e-3 and 9.2e-4 on these grids, whatever the inner
// iterations: Roe's dissipation at low Mach numbers, which this solver
// does not precondition.)
constexpr double kMach = 0.2;
constexpr double kReynolds = 100.0;
constexpr double kOmega = 2.0 * std::numbers::pi;  // period 1
constexpr double kWallSpeed = 1.0;

// Largest |u − u_exact|/U over the cells after two periods of `steps`
// steps each, on `nk` cells growing by `growth` from the plate.
double StokesError(int nk, double growth, int steps) {
  const double eta = std::sqrt(kOmega * kReynolds / 2.0);  // ρ = μ = 1
  // The top at 9 penetration depths (e^{-9} ≈ 1e-4), a slip plane.
  grid::StructuredGrid grid = testing::WallChannel(nk, 9.0 / eta, growth);
  grid.patches[5].kind = grid::BoundaryKind::kSymmetry;
  FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const IdealGas gas{kGamma};
  SchemeOptions scheme;
  scheme.flux = SchemeOptions::Flux::kRoe;
  scheme.limiter = SchemeOptions::Limiter::kNone;
  const Primitive inf = FreestreamState(kMach, kGamma, 0.0, 0.0);
  ResidualEvaluator residual(block, gas, scheme, inf);
  ViscousModel model;
  model.reynolds = kReynolds;
  model.law = ViscousModel::Law::kConstant;
  model.theta_inf = inf[4] / inf[0];
  // Isothermal at T∞, so the viscous heating leaves through the plate.
  model.wall_temperature_ratio = 1.0;
  residual.SetViscous(model);
  auto pose_at = [&](double t) {
    RigidPose pose;
    pose.pivot =
        Eigen::Vector3d(kWallSpeed / kOmega * std::sin(kOmega * t), 0.0, 0.0);
    pose.velocity =
        Eigen::Vector3d(kWallSpeed * std::cos(kOmega * t), 0.0, 0.0);
    pose.acceleration =
        Eigen::Vector3d(-kWallSpeed * kOmega * std::sin(kOmega * t), 0.0, 0.0);
    return pose;
  };
  auto exact = [&](double y, double t) {
    return kWallSpeed * std::exp(-eta * y) * std::cos(kOmega * t - eta * y);
  };
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  for (int k = -kGhost; k < block.ck() + kGhost; ++k) {
    for (int j = -kGhost; j < block.cj() + kGhost; ++j) {
      for (int i = -kGhost; i < block.ci() + kGhost; ++i) {
        const int kk = std::clamp(k, 0, block.ck() - 1);
        const double y = block.CentreReference(0, 0, kk).y();
        const Conservative q =
            gas.ToConservative({inf[0], exact(y, 0.0), 0.0, 0.0, inf[4]});
        for (int m = 0; m < kVars; ++m)
          u[kVars * block.Cell(i, j, k) + m] = q[m];
      }
    }
  }
  time::LineImplicitSolver solver(residual,
                                  time::LineRelaxationOptions{2, 10, 0.2});
  // The density residual (the solver's norm) is all but absent in this
  // flow: a fixed count of inner iterations, which the line solve along y
  // converges (twice the count changes the answer by 1e-6).
  time::PseudoTimeControls inner;
  inner.cfl = 100.0;
  inner.max_iterations = 12;
  inner.residual_drop = 15.0;
  time::DualTimeStepper stepper(solver, inner, true);
  const double dt = 1.0 / steps;
  for (int n = 1; n <= 2 * steps; ++n) {
    block.SetPose(pose_at(n * dt));
    auto report = stepper.Step(u, dt);
    EXPECT_TRUE(report.ok()) << report.status();
    if (!report.ok()) return INFINITY;
  }
  const double t = 2.0;
  double worst = 0.0;
  for (int k = 0; k < block.ck(); ++k) {
    const double y = block.CentreReference(0, 0, k).y();
    for (int i = 0; i < block.ci(); ++i) {
      const double* q = u.data() + kVars * block.Cell(i, 0, k);
      worst = std::max(worst, std::abs(q[1] / q[0] - exact(y, t)) / kWallSpeed);
    }
  }
  return worst;
}

TEST(StokesSecondProblemTest, OscillatingPlateOnAMovingGrid) {
  const double coarse = StokesError(40, 1.04, 64);
  const double fine = StokesError(80, std::sqrt(1.04), 128);
  // BDF2 and the second-order space discretization: the error falls by
  // about 4 when both spacings halve.
  EXPECT_LT(fine, 5e-3) << coarse;
  EXPECT_GT(std::log2(coarse / fine), 1.7) << coarse << " " << fine;
  std::printf("max |u - u_exact|/U after two periods: %.3e, %.3e\n", coarse,
              fine);
}

}  // namespace
}  // namespace dynderiv::flow
