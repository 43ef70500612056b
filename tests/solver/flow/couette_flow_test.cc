// Verification: compressible Couette flow between a wall at rest and a wall
// sliding along itself, both isothermal at different temperatures, against
// the exact solution for constant viscosity and conductivity (White,
// Viscous Fluid Flow, 3rd ed., sec. 3-2.2, "Couette flow with heat
// transfer"): constant pressure, u = U·y/h, and
//   θ = θ₀ + (θ₁ − θ₀)·y/h + Pr·(γ−1)/γ·U²/(2h²)·y(h − y)
// (θ = p/ρ; the last term is the viscous heating), on a grid stretched
// towards the lower wall, at second order in the normal spacing.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/flow/flow_block.h"
#include "solver/flow/residual.h"
#include "solver/time/line_implicit_solver.h"
#include "tests/solver/flow/flow_test_grids.h"

namespace dynderiv::flow {
namespace {

constexpr double kGamma = 1.4;
constexpr double kMach = 1.0;  // θ∞ = 1/(γM²): the lower wall
constexpr double kReynolds = 20.0;
constexpr double kPrandtl = 0.72;
constexpr double kWallSpeed = 1.0;
constexpr double kHeating = 1.2;  // θ₁/θ₀

struct Errors {
  double u = 0.0, theta = 0.0, pressure = 0.0;  // max over the cells
  double shear = 0.0, heat = 0.0;               // relative, on the lower wall
  bool converged = false;
};

Errors SolveCouette(int nk, double growth) {
  const grid::StructuredGrid grid = testing::WallChannel(nk, 1.0, growth);
  FlowBlock block(grid.blocks[0], grid.patches, Eigen::Vector3d::Zero());
  const IdealGas gas{kGamma};
  SchemeOptions scheme;
  scheme.flux = SchemeOptions::Flux::kRoe;
  scheme.limiter = SchemeOptions::Limiter::kNone;
  const Primitive inf = FreestreamState(kMach, kGamma, 0.0, 0.0);
  const double p0 = inf[4], theta0 = inf[4] / inf[0];
  ResidualEvaluator residual(block, gas, scheme, inf);
  ViscousModel model;
  model.reynolds = kReynolds;
  model.prandtl = kPrandtl;
  model.law = ViscousModel::Law::kConstant;
  model.theta_inf = theta0;
  model.wall_temperature_ratio = 1.0;
  residual.SetViscous(model);
  WallCondition top;
  top.no_slip = true;
  top.theta = kHeating * theta0;
  top.surface_velocity = Eigen::Vector3d(kWallSpeed, 0.0, 0.0);
  residual.SetWallCondition(5, top);

  time::LineRelaxationOptions line;
  line.sweeps = 2;
  line.refresh_interval = 10;
  line.max_relative_change = 0.2;
  time::LineImplicitSolver solver(residual, line);
  std::vector<double> u(size_t(kVars * block.StoredCells()));
  const Conservative q =
      gas.ToConservative({inf[0], 0.5 * kWallSpeed, 0.0, 0.0, p0});
  for (int64_t c = 0; c < block.StoredCells(); ++c) {
    for (int m = 0; m < kVars; ++m) u[kVars * c + m] = q[m];
  }
  // The solver's norm is the density residual, which this flow does not
  // have (no mass moves across the channel): iterate on the largest
  // residual of any equation instead.
  std::vector<double> r(u.size());
  Errors e;
  for (int it = 0; it < 3000 && !e.converged; ++it) {
    auto step = solver.Iterate(u, std::min(50.0, 5.0 + it), nullptr);
    EXPECT_TRUE(step.ok()) << step.status();
    if (!step.ok()) return e;
    residual.Evaluate(u, r);
    double worst = 0.0;
    for (int k = 0; k < block.ck(); ++k) {
      for (int i = 0; i < block.ci(); ++i) {
        const double* c = r.data() + kVars * block.Cell(i, 0, k);
        for (int m = 0; m < kVars; ++m) {
          worst = std::max(worst, std::abs(c[m]) / block.Volume(i, 0, k));
        }
      }
    }
    e.converged = worst < 1e-12;
  }
  const double heating = kPrandtl * (kGamma - 1.0) / kGamma;
  const double t1 = kHeating * theta0;
  auto exact_theta = [&](double y) {
    return theta0 + (t1 - theta0) * y +
           heating * kWallSpeed * kWallSpeed / 2.0 * y * (1.0 - y);
  };
  const std::vector<double>& w = residual.primitive();
  for (int k = 0; k < block.ck(); ++k) {
    for (int i = 0; i < block.ci(); ++i) {
      const double y = block.CentreReference(i, 0, k).y();
      const double* c = w.data() + kVars * block.Cell(i, 0, k);
      e.u = std::max(e.u, std::abs(c[1] - kWallSpeed * y));
      e.theta = std::max(e.theta, std::abs(c[4] / c[0] - exact_theta(y)));
      // The channel is closed: its pressure level is the one its mass
      // (conserved from the start) has at the final temperatures.
      const double p_mean = w[kVars * block.Cell(0, 0, 0) + 4];
      e.pressure = std::max(e.pressure, std::abs(c[4] / p_mean - 1.0));
    }
  }
  // The lower wall: τ_xy = (μ/Re)·U/h on the fluid side, and the heat flux
  // into the wall −k·dT/dy = −(μ/(Re·Pr))·γ/(γ−1)·θ'(0).
  const double tau = kWallSpeed / kReynolds;
  const double dtheta0 = (t1 - theta0) + heating * kWallSpeed * kWallSpeed / 2;
  const double q_exact =
      -dtheta0 * kGamma / ((kGamma - 1.0) * kPrandtl * kReynolds);
  for (const auto& wall : residual.wall_faces()) {
    const Eigen::Vector3d& n = block.Faces(wall.d).normal[wall.face];
    if (block.Faces(wall.d).centre0[wall.face].y() > 0.5) continue;
    // The stored normal points into the fluid here (+y): τ·n̂ is the
    // stress the fluid above exerts, +x.
    EXPECT_GT(n.y(), 0.99);
    e.shear = std::max(e.shear, std::abs(wall.viscous_stress.x() / tau - 1.0));
    e.heat = std::max(e.heat, std::abs(wall.heat_flux / q_exact - 1.0));
  }
  return e;
}

TEST(CouetteFlowTest, ExactProfilesAtSecondOrder) {
  const Errors coarse = SolveCouette(8, 1.15);
  const Errors medium = SolveCouette(16, std::sqrt(1.15));
  const Errors fine = SolveCouette(32, std::sqrt(std::sqrt(1.15)));
  for (const Errors* e : {&coarse, &medium, &fine}) {
    EXPECT_TRUE(e->converged);
    // A linear velocity and a uniform pressure are reproduced exactly.
    EXPECT_LT(e->u, 1e-9);
    EXPECT_LT(e->pressure, 1e-9);
    EXPECT_LT(e->shear, 1e-8);
  }
  const double order_1 = std::log2(coarse.theta / medium.theta);
  // Measured 8.9e-4, 2.5e-4, 6.5e-5: orders 1.84 and 1.92.
  const double order_2 = std::log2(medium.theta / fine.theta);
  EXPECT_GT(order_2, 1.8) << coarse.theta << " " << medium.theta << " "
                          << fine.theta << " (order " << order_1 << ")";
  EXPECT_LT(fine.theta, 1e-3 * kHeating);
  // The wall heat flux too (measured 3.4e-3, 9.2e-4, 2.4e-4).
  const double heat_order = std::log2(medium.heat / fine.heat);
  EXPECT_GT(heat_order, 1.8)
      << coarse.heat << " " << medium.heat << " " << fine.heat;
}

}  // namespace
}  // namespace dynderiv::flow
