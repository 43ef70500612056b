// A laminar section on its default grid: the O-grid smoothed for viscous
// flow (spec/case_defaults.cc) converges its steady solve, and the friction
// drag of a thin diamond at zero incidence is that of its two sides as flat
// plates, by Eckert's reference-temperature estimate (Eckert, J. Aeronaut.
// Sci. 22, 1955; White, "Viscous Fluid Flow", 3rd ed., sec. 7-8), plus what
// the weak leading-edge interaction of a plate at Re 1e5 adds to it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/run/steady_run.h"
#include "solver/spec/case_file.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

constexpr double kGamma = 1.4, kMach = 2.0, kReynolds = 1e5;

// C_F·√Re of one side of a plate of length Lref: twice the local
// Cf·√Re_x = 0.664·√C* at the reference temperature T*/T_e = 0.5 +
// 0.039·M² + 0.5·T_w/T_e, the wall adiabatic (recovery factor √Pr),
// C* = ρ*μ*/(ρ_e μ_e) = (μ*/μ_e)/(T*/T_e) by Sutherland's law (S/T∞ =
// `sutherland_ratio`).
double EckertMeanFriction(double prandtl, double sutherland_ratio) {
  const double recovery = std::sqrt(prandtl);
  const double wall = 1 + recovery * 0.5 * (kGamma - 1) * kMach * kMach;
  const double t = 0.5 + 0.039 * kMach * kMach + 0.5 * wall;
  const double s = sutherland_ratio;
  const double mu = t * std::sqrt(t) * (1 + s) / (t + s);
  return 2 * 0.664 * std::sqrt(mu / t);
}

TEST(LaminarSectionTest, ThinDiamondConvergesOnItsDefaultGrid) {
  auto spec = spec::ParseCaseJson(R"({"name": "laminar diamond",
      "geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.005,
                               "chord": 1}},
      "grid": {"target_y_plus": 1},
      "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e5},
      "motion": {"steady": {}},
      "numerics": {"steady_residual_drop": 8,
                   "steady_max_iterations": 300}})",
                                  "laminar diamond");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto setup = test::ResolvedFlow(*spec);
  ASSERT_TRUE(setup.ok()) << setup.status();
  auto result = run::RunSteady(*setup);
  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_TRUE(result->viscous_coefficients.has_value());
  ASSERT_TRUE(setup->viscous.has_value());
  const double friction = result->viscous_coefficients->CA;
  const double estimate = 2 *
                          EckertMeanFriction(setup->viscous->prandtl,
                                             setup->viscous->sutherland_ratio) /
                          std::sqrt(kReynolds);
  std::printf(
      "0.5 %% diamond, M 2, Re 1e5: %d iterations, %.2f orders; friction CA "
      "%.6f, Eckert %.6f (%+.1f %%)\n",
      result->convergence.iterations, result->convergence.orders_dropped,
      friction, estimate, 100 * (friction / estimate - 1));
  EXPECT_TRUE(result->convergence.converged)
      << result->convergence.orders_dropped << " orders in "
      << result->convergence.iterations;
  // The weak interaction raises a plate's friction by O(M³/√Re_x) near its
  // leading edge: +9.7 % here, +5.5 % at Re 1e6 (docs/viscous_flow.md);
  // never below the estimate.
  EXPECT_GT(friction, estimate);
  EXPECT_LT(friction, 1.15 * estimate);
  // Symmetric: CN of 1e-4 would be 0.0025° of incidence.
  EXPECT_LT(std::abs(result->coefficients.CN), 1e-4);
}

}  // namespace
}  // namespace dynderiv
