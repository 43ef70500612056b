// The turbulent flat plate with Spalart–Allmaras: at Mach 0.2 the NASA
// Turbulence Modeling Resource's 2-D zero-pressure-gradient case against
// its CFL3D and FUN3D results, at Mach 2.5 against the Van Driest II
// transformation of the Kármán–Schoenherr law evaluated in the test from
// the computed layer's momentum thickness (Hopkins & Inouye, AIAA J. 9,
// 1971; the comparison Roy & Blottner, Prog. Aerosp. Sci. 42, 2006, make
// for the turbulence models). The grids are the coarse levels of
// docs/turbulent_plate_study.py, which carries the three-grid study.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "solver/run/steady_run.h"
#include "solver/spec/flow_setup.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

constexpr double kGamma = 1.4;
constexpr double kSutherlandK = 110.4;
// The Resource's Cf at x = 0.970084 on its finest grid, 545 × 385
// (FlatPlate/SA/cf_convergence.dat): CFL3D 0.00270562, FUN3D 0.00270540;
// the drag on the plate's area 2: 0.00285985 and 0.00285247.
constexpr double kTmrStation = 0.970084071;
constexpr double kTmrCf = 0.270562153e-2, kTmrCd = 0.285985288e-2;

// `upstream`, `height` and `leading_edge_spacing` in Lref (the spec's are
// in plate lengths).
v1::CaseSpec Plate(double mach, double length, double upstream, double height,
                   int axial, int normal, double wall_spacing,
                   double leading_edge_spacing, double growth_limit) {
  v1::CaseSpec spec;
  spec.set_name("turbulent flat plate");
  auto* plate = spec.mutable_geometry()->mutable_flat_plate();
  plate->set_length(length);
  plate->set_upstream_length(upstream / length);
  plate->set_height(height / length);
  plate->set_leading_edge_spacing(leading_edge_spacing / length);
  spec.mutable_reference()->set_length(1.0);
  spec.mutable_grid()->set_axial(axial);
  spec.mutable_grid()->set_normal(normal);
  spec.mutable_grid()->set_wall_spacing(wall_spacing);
  spec.mutable_grid()->set_growth_limit(growth_limit);
  spec.mutable_flow()->set_mach(mach);
  spec.mutable_flow()->set_model(v1::FlowSpec::RANS_SA);
  spec.mutable_flow()->set_reynolds(5e6);
  spec.mutable_flow()->set_temperature_k(300.0);
  auto* numerics = spec.mutable_numerics();
  numerics->set_newton_switch(0);
  numerics->set_cfl_max(1e7);
  numerics->set_krylov_dimension(30);
  numerics->set_line_order("planes");
  numerics->set_steady_residual_drop(8.0);
  numerics->set_steady_max_iterations(500);
  return spec;
}

struct Solved {
  spec::FlowSetup setup;
  run::SteadyResult result;
};

std::optional<Solved> Solve(const v1::CaseSpec& spec) {
  auto setup = test::ResolvedFlow(spec);
  EXPECT_TRUE(setup.ok()) << setup.status();
  if (!setup.ok()) return std::nullopt;
  auto result = run::RunSteady(*setup);
  EXPECT_TRUE(result.ok()) << result.status();
  if (!result.ok()) return std::nullopt;
  EXPECT_TRUE(result->convergence.converged)
      << result->convergence.orders_dropped << " orders in "
      << result->convergence.iterations;
  return Solved{*std::move(setup), *std::move(result)};
}

// Cf along x at `x`, linear between the wall faces that bracket it.
double FrictionAt(const run::SteadyResult& r, double x) {
  for (size_t a = 0; a + 1 < r.wall.size(); ++a) {
    const double x0 = r.wall[a].centre.x(), x1 = r.wall[a + 1].centre.x();
    if (x0 <= x && x <= x1) {
      const double t = (x - x0) / (x1 - x0);
      return (1 - t) * r.wall[a].cf.x() + t * r.wall[a + 1].cf.x();
    }
  }
  ADD_FAILURE() << "no wall faces bracket x = " << x;
  return NAN;
}

// μ/μ∞ by Sutherland's law at T/T∞ = t, T∞ = 300 K.
double Viscosity(double t) {
  const double s = kSutherlandK / 300.0;
  return t * std::sqrt(t) * (1 + s) / (t + s);
}

// The Van Driest II friction of the column of cells whose wall face is
// nearest `x` (Hopkins & Inouye 1971, eqs. 10–15, recovery factor 0.89):
// F_c = (T_w/T_e − 1)/(asin α + asin β)², Re_θ,inc = (μ_e/μ_w)Re_θ,
// 1/Cf_inc = 17.08 (log Re_θ,inc)² + 25.11 log Re_θ,inc + 6.012
// (Kármán–Schoenherr), Cf = Cf_inc/F_c. The edge is the column's fastest
// cell, T_w the first cell's (the wall is adiabatic). Also the computed Cf
// there.
struct Comparison {
  double computed, van_driest, re_theta;
};

Comparison VanDriestII(const Solved& s, double mach, double x) {
  const grid::StructuredBlock& block = s.setup.geometry_units_grid.blocks[0];
  const int ci = block.ni() - 1, ck = block.nk() - 1;
  int column = 0;
  double nearest = INFINITY;
  for (int i = 0; i < ci; ++i) {
    const double xc =
        0.5 * (block.Point(i, 0, 0).x() + block.Point(i + 1, 0, 0).x());
    if (std::abs(xc - x) < nearest) {
      nearest = std::abs(xc - x);
      column = i;
    }
  }
  const run::FlowFields& f = s.result.fields[0];
  auto cell = [&](int k) { return column + int64_t{ci} * k; };
  auto temperature = [&](int k) {  // T/T∞ = γM²p/ρ
    return kGamma * mach * mach * f.pressure[cell(k)] / f.density[cell(k)];
  };
  // The layer's edge: 1.5 times the height where u first reaches 99.5 %
  // of the column's fastest, below the compression behind the leading
  // edge's weak shock (whose slower, denser flow would add to θ).
  std::vector<double> top(size_t(ck) + 1, 0.0);  // the cells' upper faces
  for (int k = 0; k < ck; ++k) {
    top[size_t(k) + 1] =
        top[size_t(k)] +
        0.5 *
            ((block.Point(column, 0, k + 1) - block.Point(column, 0, k))
                 .norm() +
             (block.Point(column + 1, 0, k + 1) - block.Point(column + 1, 0, k))
                 .norm());
  }
  double fastest = 0.0;
  for (int k = 0; k < ck; ++k)
    fastest = std::max(fastest, f.velocity[3 * cell(k)]);
  int layer = 0;
  while (layer < ck - 1 && f.velocity[3 * cell(layer)] < 0.995 * fastest)
    ++layer;
  int edge = layer;
  while (edge < ck - 1 && top[size_t(edge)] < 1.5 * top[size_t(layer)]) ++edge;
  const double rho_e = f.density[cell(edge)], u_e = f.velocity[3 * cell(edge)];
  double theta = 0.0;
  for (int k = 0; k < edge; ++k) {
    const double ratio = f.velocity[3 * cell(k)] / u_e;
    theta += f.density[cell(k)] / rho_e * ratio * (1 - ratio) *
             (top[size_t(k) + 1] - top[size_t(k)]);
  }
  const double t_e = temperature(edge), t_w = temperature(0);
  const double mu_e = Viscosity(t_e), mu_w = Viscosity(t_w);
  const double mach_e = mach * u_e / std::sqrt(t_e);
  const double re_theta = 5e6 * rho_e * u_e * theta / mu_e;
  const double tw_te = t_w / t_e;
  const double m = 0.89 * 0.5 * (kGamma - 1) * mach_e * mach_e;
  const double a = std::sqrt(m / tw_te), b = (1 + m) / tw_te - 1;
  const double root = std::sqrt(b * b + 4 * a * a);
  const double alpha = (2 * a * a - b) / root, beta = b / root;
  const double asin_sum = std::asin(alpha) + std::asin(beta);
  const double f_c = mach_e > 0.3 ? (tw_te - 1) / (asin_sum * asin_sum) : 1.0;
  const double log_re = std::log10(mu_e / mu_w * re_theta);
  const double cf_inc =
      1.0 / (17.08 * log_re * log_re + 25.11 * log_re + 6.012);
  return {FrictionAt(s.result, x), cf_inc / f_c, re_theta};
}

TEST(TurbulentFlatPlateTest, MachPoint2MatchesTheResourceAtItsStation) {
  // The study's coarsest level: 64 plate cells (77 in all) × 48, the first
  // cell 1.06e-5 high (y⁺ ≈ 2), the leading-edge cell 0.004 long.
  auto s = Solve(Plate(0.2, 2.0, 0.33, 1.0, 64, 48, 1.06e-5, 0.004, 1.3));
  ASSERT_TRUE(s.has_value());
  const double cf = FrictionAt(s->result, kTmrStation);
  const double cd = s->result.coefficients.CA / 2.0;
  const Comparison vd = VanDriestII(*s, 0.2, kTmrStation);
  std::printf(
      "M 0.2, %lld cells: %d iterations, %.2f orders; Cf(0.97) %.6f (%+.2f %% "
      "of CFL3D's finest), CD %.6f (%+.2f %%); Karman-Schoenherr at Re_theta "
      "%.0f: %.6f\n",
      static_cast<long long>(s->setup.geometry_units_grid.CellCount()),
      s->result.convergence.iterations, s->result.convergence.orders_dropped,
      cf, 100 * (cf / kTmrCf - 1), cd, 100 * (cd / kTmrCd - 1), vd.re_theta,
      vd.van_driest);
  // The Resource's own coarse grids (816 and 3 264 cells) were 3.3 % and
  // 0.84 % above its finest with CFL3D, 1.4 % and 0.39 % below with FUN3D.
  EXPECT_LT(std::abs(cf / kTmrCf - 1), 0.03);
  EXPECT_LT(std::abs(cd / kTmrCd - 1), 0.03);
}

TEST(TurbulentFlatPlateTest, MachTwoPointFiveAdiabaticIsVanDriestII) {
  // The plate 0–1 behind 0.2 of symmetry plane, the top at 0.5: 64 × 64,
  // the first cell 1.06e-5 (y⁺ about 1 on the hot adiabatic wall). With
  // 48 cells up to the top (the normal growth 1.22) Newton lost its CFL
  // 5 orders down: the leading edge's weak shock crosses cells there 4 %
  // of the height tall (docs/viscous_flow.md).
  auto s = Solve(Plate(2.5, 1.0, 0.2, 0.5, 64, 64, 1.06e-5, 0.002, 1.15));
  ASSERT_TRUE(s.has_value());
  std::printf("M 2.5, %d iterations, %.2f orders, y+ max %.2f\n",
              s->result.convergence.iterations,
              s->result.convergence.orders_dropped,
              s->result.y_plus ? s->result.y_plus->max : NAN);
  for (double x : {0.3, 0.5, 0.7, 0.9}) {
    const Comparison c = VanDriestII(*s, 2.5, x);
    std::printf(
        "  x %.1f: Re_theta %.0f, Cf %.6f, Van Driest II %.6f (%+.2f %%)\n", x,
        c.re_theta, c.computed, c.van_driest,
        100 * (c.computed / c.van_driest - 1));
    EXPECT_LT(std::abs(c.computed / c.van_driest - 1), 0.05) << "x = " << x;
  }
}

}  // namespace
}  // namespace dynderiv
