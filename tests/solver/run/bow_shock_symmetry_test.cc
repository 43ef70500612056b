// A blunt cone at α 0 in Euler flow at Mach 4 has an axisymmetric bow
// shock. Held at CFL 5 with line iterations (a slow pseudo-time march
// that lets any unstable mode of the discretization grow), Roe's flux
// alone let the shock's position decouple from one meridian to the next
// beside the axis, where the cells are thinnest across the shock: the
// carbuncle (Quirk, Int. J. Numer. Meth. Fluids 18, 1994). With Rusanov's
// flux in the shock's cells (numerics.carbuncle_fix) the pressure behind
// it is as axisymmetric as NND's, whose Steger–Warming splitting has no
// such mode; both differ from exact symmetry by the pattern that 8 cells
// around leave on this grid (with Roe alone the departure grows: 0.53 at
// 250 iterations, 2.4 at 400).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::run {
namespace {

constexpr char kCase[] = R"({"name": "blunt cone bow shock",
    "geometry": {"blunt_cone": {"half_angle_deg": 10, "nose_radius": 0.15,
                                "base_radius": 0.5}},
    "grid": {"axial": 24, "circumferential": 8, "normal": 24,
             "half_body": true, "growth_limit": 1.3},
    "flow": {"mach": 4},
    "reference": {"moment_center": {"x": 1}},
    "motion": {"steady": {}},
    "numerics": {"inner_solver": "line_implicit", "cfl": 5,
                 "steady_max_iterations": 250, "steady_residual_drop": 8}})";

// The largest departure from axisymmetry of the pressure in the cells
// beside the axis (the first three stations, every layer out to the far
// field): max over those of |p − p̄|/p̄, p̄ the mean around.
double AxisPressureAsymmetry(const std::string& scheme, bool fix) {
  auto spec = spec::ParseCaseJson(kCase, "test case");
  EXPECT_TRUE(spec.ok()) << spec.status();
  spec->mutable_numerics()->set_scheme(scheme);
  if (scheme == "roe") spec->mutable_numerics()->set_carbuncle_fix(fix);
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  EXPECT_TRUE(resolved.ok()) << resolved.status();
  auto result = RunCase(resolved->flow, resolved->plan, RunControls());
  EXPECT_TRUE(result.ok()) << result.status();
  const std::vector<double>& p = result->steady.fields[0].pressure;
  const int ci = 24, cj = 8, ck = 24;
  EXPECT_EQ(p.size(), size_t(ci * cj * ck));
  double worst = 0.0;
  for (int k = 0; k < ck; ++k) {
    for (int i = 0; i < 3; ++i) {
      double mean = 0.0;
      for (int j = 0; j < cj; ++j) mean += p[i + ci * (j + cj * k)] / cj;
      for (int j = 0; j < cj; ++j) {
        worst =
            std::max(worst, std::abs(p[i + ci * (j + cj * k)] - mean) / mean);
      }
    }
  }
  std::printf("%s%s: pressure beside the axis %.3f off axisymmetric, CN %.2e\n",
              scheme.c_str(), fix ? " with the carbuncle fix" : "", worst,
              result->coefficients.CN);
  return worst;
}

TEST(BowShockSymmetryTest, RoesCarbuncleIsGoneWithCarbuncleFix) {
  const double nnd = AxisPressureAsymmetry("nnd", false);
  const double roe = AxisPressureAsymmetry("roe", false);
  const double fixed = AxisPressureAsymmetry("roe", true);
  // Measured: 0.061, 0.53 and 0.030.
  EXPECT_LT(nnd, 0.1);        // the pattern of 8 cells around
  EXPECT_GT(roe, 5.0 * nnd);  // the carbuncle
  EXPECT_LT(fixed, nnd);
}

// At an angle the bow shock's cells are no longer symmetric and Newton's
// linear solves lean on the implicit operator there: with Roe's |Â| alone
// in the faces the residual blends with Rusanov's, Newton–Krylov (the
// default inner solver) fell 0.0 orders in 400 iterations at α 1° on this
// grid; with the blend in the operator too, 8 orders in 332.
TEST(BowShockSymmetryTest, NewtonConvergesRoeWithTheFixAtAnAngle) {
  auto spec = spec::ParseCaseJson(kCase, "test case");
  ASSERT_TRUE(spec.ok()) << spec.status();
  spec->mutable_numerics()->set_scheme("roe");  // the fix by default
  spec->mutable_numerics()->clear_inner_solver();
  spec->mutable_numerics()->clear_cfl();
  spec->mutable_numerics()->set_steady_max_iterations(400);
  spec->mutable_flow()->set_alpha_deg(1.0);
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  ASSERT_TRUE(resolved->flow.scheme.carbuncle_fix);
  auto result = RunCase(resolved->flow, resolved->plan, RunControls());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->steady.convergence.converged);
  EXPECT_GE(result->steady.convergence.orders_dropped, 8.0);
}

}  // namespace
}  // namespace dynderiv::run
