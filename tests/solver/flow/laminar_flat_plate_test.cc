// The laminar flat plate against the boundary-layer similarity solution,
// solved here by shooting for the test's own Mach number, Prandtl number
// and Sutherland's law (the Illingworth–Levy–Lees form; at Mach 0.3 it is
// Blasius's 0.664 within 0.2 %). The case goes the user's way: a
// geometry.flat_plate spec → grid → steady Newton–Krylov → wall friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "solver/run/steady_run.h"
#include "solver/spec/flow_setup.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

constexpr double kGamma = 1.4, kPrandtl = 0.72;
constexpr double kSutherlandOverT = 110.4 / 288.15;

// The compressible similarity solution of a zero-pressure-gradient
// laminar layer (White, Viscous Fluid Flow, 3rd ed., sec. 7-3):
//   (C f'')' + f f'' = 0,  (C g'/Pr)' + f g' + (γ−1) M² C f''² = 0,
// g = T/T_e, C = ρμ/(ρ_e μ_e) = (μ/μ_e)/g; f = f' = 0 and g' = 0 (an
// adiabatic wall) at η = 0, f' = g = 1 far out. Cf·√Re_x = √2·C_w·f''(0).
struct Similarity {
  double cf_sqrt_rex;
  double wall_temperature_ratio;
};

// μ/μ_e by Sutherland's law at g = T/T_e.
double Viscosity(double g) {
  return g * std::sqrt(g) * (1 + kSutherlandOverT) / (g + kSutherlandOverT);
}

double ChapmanRubesin(double g) { return Viscosity(g) / g; }

// Integrates from the wall with f''(0) = a, g(0) = b; returns f'(η∞) − 1,
// g(η∞) − 1.
std::array<double, 2> Shoot(double mach, double a, double b) {
  // y = (f, f', C f'', g, C g'/Pr).
  auto rhs = [mach](const std::array<double, 5>& y) {
    const double c = ChapmanRubesin(y[3]);
    const double fpp = y[2] / c, gp = y[4] * kPrandtl / c;
    return std::array<double, 5>{
        y[1], fpp, -y[0] * fpp, gp,
        -y[0] * gp - (kGamma - 1) * mach * mach * c * fpp * fpp};
  };
  std::array<double, 5> y = {0, 0, a * ChapmanRubesin(b), b, 0};
  constexpr double kEtaEnd = 12.0, h = 0.005;
  for (double eta = 0; eta < kEtaEnd - 1e-12; eta += h) {
    auto add = [&y](const std::array<double, 5>& k, double s) {
      std::array<double, 5> out;
      for (int m = 0; m < 5; ++m) out[m] = y[m] + s * k[m];
      return out;
    };
    const auto k1 = rhs(y), k2 = rhs(add(k1, h / 2)), k3 = rhs(add(k2, h / 2)),
               k4 = rhs(add(k3, h));
    for (int m = 0; m < 5; ++m) {
      y[m] += h / 6 * (k1[m] + 2 * k2[m] + 2 * k3[m] + k4[m]);
    }
  }
  return {y[1] - 1.0, y[3] - 1.0};
}

Similarity SolveSimilarity(double mach) {
  // Newton on (a, b) with difference-quotient derivatives.
  double a = 0.47,
         b = 1.0 + 0.5 * std::sqrt(kPrandtl) * (kGamma - 1) * mach * mach;
  for (int it = 0; it < 30; ++it) {
    const auto r = Shoot(mach, a, b);
    if (std::hypot(r[0], r[1]) < 1e-12) break;
    const double da = 1e-7, db = 1e-7;
    const auto ra = Shoot(mach, a + da, b), rb = Shoot(mach, a, b + db);
    const double j00 = (ra[0] - r[0]) / da, j01 = (rb[0] - r[0]) / db;
    const double j10 = (ra[1] - r[1]) / da, j11 = (rb[1] - r[1]) / db;
    const double det = j00 * j11 - j01 * j10;
    a -= (j11 * r[0] - j01 * r[1]) / det;
    b -= (-j10 * r[0] + j00 * r[1]) / det;
  }
  return {std::sqrt(2.0) * ChapmanRubesin(b) * a, b};
}

TEST(SimilaritySolutionTest, IncompressibleLimitIsBlasius) {
  // Blasius: f''(0) = 0.33206 in the η = y√(U/νx) scaling, 0.664 for
  // Cf·√Re_x (Schlichting, Boundary-Layer Theory, table 7.1).
  const Similarity s = SolveSimilarity(1e-3);
  EXPECT_NEAR(s.cf_sqrt_rex, 0.66412, 2e-4);
  EXPECT_NEAR(s.wall_temperature_ratio, 1.0, 1e-5);
}

// The plate of one case: Re per Lref = 1, and the first cell height.
struct PlateGrid {
  double reynolds;
  double wall_spacing;
  int normal;
};

// The plate 1.5 Lref long: the outlet's p∞ is
// then far enough behind the compared span 0.2 ≤ x ≤ 1 that the favourable
// gradient it draws does not reach it (with the outlet at x = 1, Cf·√Re_x
// rose 1.7 % above Blasius by x = 0.9). The NASA Turbulence Modeling
// Resource's plate runs on to x = 2 for its x = 0.97 station likewise.
v1::CaseSpec Plate(double mach, const PlateGrid& plate) {
  v1::CaseSpec spec;
  spec.set_name("laminar flat plate");
  spec.mutable_geometry()->mutable_flat_plate()->set_length(1.5);
  spec.mutable_reference()->set_length(1.0);
  spec.mutable_grid()->set_axial(80);
  spec.mutable_grid()->set_normal(plate.normal);
  spec.mutable_grid()->set_wall_spacing(plate.wall_spacing);
  spec.mutable_flow()->set_mach(mach);
  spec.mutable_flow()->set_model(v1::FlowSpec::LAMINAR);
  spec.mutable_flow()->set_reynolds(plate.reynolds);
  spec.mutable_flow()->set_prandtl(kPrandtl);
  // 10 Krylov vectors stall 4 orders down on this grid (docs/
  // viscous_flow.md); 20 with the lines in planes converge 5 orders in
  // about 100 iterations (in colours the Mach 0.3 plate stalls near 4).
  spec.mutable_numerics()->set_krylov_dimension(20);
  spec.mutable_numerics()->set_line_order("planes");
  spec.mutable_numerics()->set_steady_residual_drop(5.0);
  spec.mutable_numerics()->set_steady_max_iterations(400);
  return spec;
}

struct PlateResult {
  double worst_to_similarity = 0.0;  // largest |Cf·√Re_x / similarity − 1|
  double worst_to_blasius = 0.0;     // the same against 0.664
  double y_plus_error = 0.0;         // at x = 0.5, against the similarity
};

PlateResult RunPlate(double mach, const PlateGrid& plate,
                     const Similarity& similarity) {
  PlateResult out;
  const double re = plate.reynolds;
  auto setup = test::ResolvedFlow(Plate(mach, plate));
  EXPECT_TRUE(setup.ok()) << setup.status();
  if (!setup.ok()) return out;
  auto result = run::RunSteady(*setup);
  EXPECT_TRUE(result.ok()) << result.status();
  if (!result.ok()) return out;
  EXPECT_TRUE(result->convergence.converged)
      << result->convergence.orders_dropped << " orders in "
      << result->convergence.iterations;
  int count = 0;
  double nearest_half = INFINITY;
  for (const auto& w : result->wall) {
    const double x = w.centre.x();
    if (x < 0.2 || x > 1.0) continue;
    const double value = w.cf.x() * std::sqrt(re * x);
    out.worst_to_similarity = std::max(
        out.worst_to_similarity, std::abs(value / similarity.cf_sqrt_rex - 1));
    out.worst_to_blasius =
        std::max(out.worst_to_blasius, std::abs(value / 0.664 - 1));
    ++count;
    if (std::abs(x - 0.5) < nearest_half) {
      nearest_half = std::abs(x - 0.5);
      // y⁺ = Δs·Re·√(ρ_w τ_w)/μ_w, τ_w = Cf/2, ρ_w = 1/g_w, μ_w by
      // Sutherland at g_w: what the similarity solution says y⁺ must be.
      const double g = similarity.wall_temperature_ratio;
      const double mu = Viscosity(g);
      const double cf = similarity.cf_sqrt_rex / std::sqrt(re * x);
      const double expected =
          plate.wall_spacing * re * std::sqrt(cf / 2 / g) / mu;
      out.y_plus_error = w.y_plus / expected - 1;
    }
  }
  EXPECT_GT(count, 20);
  // The run result's summary spans the samples (the leading edge has the
  // largest: the shear is singular there).
  EXPECT_TRUE(result->y_plus.has_value());
  if (!result->y_plus) return out;
  double y_min = INFINITY, y_max = 0.0;
  for (const auto& w : result->wall) {
    y_min = std::min(y_min, w.y_plus);
    y_max = std::max(y_max, w.y_plus);
  }
  EXPECT_EQ(result->y_plus->min, y_min);
  EXPECT_EQ(result->y_plus->max, y_max);
  EXPECT_GT(result->y_plus->mean, y_min);
  EXPECT_LT(result->y_plus->mean, y_max);
  std::printf(
      "M %.1f: %d iterations, %.2f orders; Cf sqrt(Re_x) over 0.2..1 within "
      "%.2f %% of the similarity solution (%.5f), %.2f %% of 0.664; y+ at "
      "x = 0.5 %+.2f %%\n",
      mach, result->convergence.iterations, result->convergence.orders_dropped,
      100 * out.worst_to_similarity, similarity.cf_sqrt_rex,
      100 * out.worst_to_blasius, 100 * out.y_plus_error);
  return out;
}

TEST(LaminarFlatPlateTest, MachPoint3FrictionIsBlasius) {
  const Similarity s = SolveSimilarity(0.3);
  // Compressibility at Mach 0.3 moves Cf·√Re_x 0.1 % below Blasius.
  EXPECT_NEAR(s.cf_sqrt_rex, 0.664, 0.002);
  const PlateResult r = RunPlate(0.3, {1e5, 2e-4, 52}, s);
  // Measured 2026-12-17: 0.75 % and 0.85 %, y+ 0.2 %.
  EXPECT_LT(r.worst_to_blasius, 0.02);
  EXPECT_LT(r.worst_to_similarity, 0.015);
  EXPECT_LT(std::abs(r.y_plus_error), 0.03);
}

TEST(LaminarFlatPlateTest, MachTwoAdiabaticFrictionIsTheSimilaritySolution) {
  const Similarity s = SolveSimilarity(2.0);
  // Re = 2e5: the layer's displacement raises the pressure ahead by
  // γM²/√(M²−1)·dδ*/dx, 3.7 % of p∞ at x = 0.2 with Re = 1e5 (Cp 0.013
  // computed), and the falling pressure put Cf 2.3 % above the
  // zero-gradient similarity solution there; the effect goes as 1/√Re.
  // Measured 2026-12-17: 1.37 % (45 iterations), y+ 1.35 %. (Re = 3e5
  // gives 0.97 % but took 1043 iterations: docs/viscous_flow.md.)
  const PlateResult r = RunPlate(2.0, {2e5, 1.5e-4, 54}, s);
  EXPECT_LT(r.worst_to_similarity, 0.02);
  EXPECT_LT(std::abs(r.y_plus_error), 0.03);
}

}  // namespace
}  // namespace dynderiv
