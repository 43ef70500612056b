// The blunt cone's RANS steady start (Mach 4, Re_D 7.4e5, y⁺ 1 wall) from
// the uniform flow on the defaults: the bow shock has to stand off the nose
// through cells whose state changes twentyfold. Before the steady solve
// began with LU-SGS (newton_krylov_solver.h) Newton–Krylov lost positivity
// at iteration 324 on this grid. Checked against modified Newtonian theory
// (the normal force of a blunt cone at Mach 4 is a pressure force, which
// Newtonian theory gets within a few per cent) and a laminar-or-turbulent
// friction drag of a plausible size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

#include "solver/run/history_channels.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv::run {
namespace {

constexpr char kCase[] = R"({"name": "blunt cone RANS steady start",
    "geometry": {"blunt_cone": {"half_angle_deg": 10, "nose_radius": 0.15,
                                "base_radius": 0.5}},
    "grid": {"axial": 32, "circumferential": 4, "normal": 36,
             "half_body": true, "target_y_plus": 1, "growth_limit": 1.3},
    "flow": {"mach": 4, "model": "RANS_SA", "reynolds": 7.4e5,
             "temperature_k": 216.65, "alpha_deg": 5},
    "reference": {"moment_center": {"x": 1}},
    "numerics": {"steady_max_iterations": 800}})";

// Modified Newtonian theory's CN_α among the case's estimates (0: none).
double NewtonianCnAlpha(const spec::ResolvedCase& resolved) {
  for (const auto& e : resolved.estimates) {
    if (e.theory != "newtonian") continue;
    for (const auto& d : e.derivatives) {
      if (d.name == "CN_alpha") return d.value;
    }
  }
  return 0.0;
}

TEST(BluntConeRansStartTest, ConvergesFromTheUniformFlowOnTheDefaults) {
  auto spec = spec::ParseCaseJson(kCase, "test case");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  auto result = RunCase(resolved->flow, resolved->plan, run::RunControls());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->converged);
  EXPECT_EQ(result->unconverged_solves, 0);
  ASSERT_TRUE(result->y_plus.has_value());
  EXPECT_LT(result->y_plus->max, 1.0);

  const double newtonian_cn_alpha = NewtonianCnAlpha(*resolved);
  ASSERT_GT(newtonian_cn_alpha, 0.0);
  const double alpha = 5.0 * std::numbers::pi / 180.0;
  // Measured 0.1467 against Newtonian's 0.1450.
  EXPECT_NEAR(result->coefficients.CN, newtonian_cn_alpha * alpha,
              0.05 * newtonian_cn_alpha * alpha);
  // The friction's axial force, of the size a flat plate of the body's
  // wetted area (4.1 of the 0.785 reference area, Re_L 1.5e6) gives:
  // 0.005 laminar to 0.018 turbulent, incompressible (Blasius, Prandtl's
  // 0.074·Re^−1/5; Mach 4 lowers both). Measured 0.0104 of the 0.138 total.
  ASSERT_TRUE(result->viscous_coefficients.has_value());
  EXPECT_GT(result->viscous_coefficients->CA, 0.003);
  EXPECT_LT(result->viscous_coefficients->CA, 0.02);
}

// Stops the run once the steady start is recorded (step 0), keeping it.
class StartSample : public RunObserver {
 public:
  explicit StartSample(CancelToken& token) : token_(token) {}
  void OnStep(const StepSample& sample) override {
    if (sample.step != 0) return;
    start_ = sample.channels;
    token_.Cancel();
  }
  const std::map<std::string, double>& start() const { return start_; }

 private:
  CancelToken& token_;
  std::map<std::string, double> start_;
};

// The free vibration's start: the body pitched 5° in a flow at 0°, the grid
// rotated rather than the freestream. Newton's residual wanders here (ν̃'s
// front along the layer); halving the CFL at every rise held it on its
// floor between 5 and 17 for 1 500 iterations on 32 × 8 × 36 (2026-12-18,
// docs/viscous_flow.md), and on this grid it stopped at the cap of 800,
// 3.90 orders down. Letting rises under 10 % pass, it converges.
TEST(BluntConeRansStartTest, PitchedBodyOfTheFreeVibrationConverges) {
  auto spec = spec::ParseCaseJson(kCase, "test case");
  ASSERT_TRUE(spec.ok()) << spec.status();
  spec->mutable_flow()->set_alpha_deg(0);
  spec->clear_motion();
  v1::FreeMotion& free = *spec->mutable_motion()->mutable_free();
  free.set_initial_deg(5);
  free.set_inertia(20);
  free.set_duration(170);
  spec->mutable_numerics()->set_time_step(1);
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  CancelToken token;
  StartSample sample(token);
  RunControls controls;
  controls.cancel = &token;
  controls.observers = {&sample};
  auto result = RunCase(resolved->flow, resolved->plan, controls);
  ASSERT_TRUE(result.ok()) << result.status();
  const std::map<std::string, double>& start = sample.start();
  ASSERT_TRUE(start.count(channel::kInnerConverged));
  EXPECT_EQ(start.at(channel::kInnerConverged), 1.0);
  EXPECT_GE(start.at(channel::kResidualDrop), 6.0);
  // The same flow as the α 5° start above, in body axes.
  const double newtonian_cn_alpha = NewtonianCnAlpha(*resolved);
  ASSERT_GT(newtonian_cn_alpha, 0.0);
  const double cn = newtonian_cn_alpha * 5.0 * std::numbers::pi / 180.0;
  std::printf(
      "pitched start: %.0f iterations, %.2f orders, CN %.4f against "
      "Newtonian %.4f\n",
      start.at(channel::kInnerIterations), start.at(channel::kResidualDrop),
      start.at(channel::kCN), cn);
  EXPECT_NEAR(std::abs(start.at(channel::kCN)), cn, 0.05 * cn);
}

// At α 0 on 32 × 8 × 36 standard SA never settles: its ft2 term lets a
// laminar patch of the nose's layer, where the freestream's ν̃ only just
// makes it turbulent, grow and shrink (ν̃ in the wall cells at i 5 changed
// by 60 % over 10 iterations), and the residual stalled 4.6 orders down in
// 300 iterations with NND and with Roe (2026-12-25, docs/viscous_flow.md).
// Fully turbulent (flow.sa_ft2 false, as the bundled case) it converges;
// measured 8 orders in 183 iterations, with the axial force the same to
// 0.03 %. Roe's flux alone, as here, converges a carbuncled state (CN
// 1.3e-4 at α 0); with numerics.carbuncle_fix, 8.22 orders in 154, CN
// −3.5e-9 (docs/viscous_flow.md).
TEST(BluntConeRansStartTest, FullyTurbulentNoseConvergesAtZeroIncidence) {
  auto spec = spec::ParseCaseJson(kCase, "test case");
  ASSERT_TRUE(spec.ok()) << spec.status();
  spec->mutable_grid()->set_circumferential(8);
  spec->mutable_flow()->set_alpha_deg(0);
  spec->mutable_flow()->set_sa_ft2(false);
  spec->mutable_numerics()->set_steady_max_iterations(250);
  spec->mutable_numerics()->set_steady_residual_drop(8);
  auto resolved = spec::ResolveCase(*spec, spec::ResolveOptions());
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  auto result = RunCase(resolved->flow, resolved->plan, run::RunControls());
  ASSERT_TRUE(result.ok()) << result.status();
  std::printf("α 0, SA-noft2: %d iterations, %.2f orders, CA %.5f, CN %.2e\n",
              result->steady.convergence.iterations,
              result->steady.convergence.orders_dropped,
              result->coefficients.CA, result->coefficients.CN);
  EXPECT_TRUE(result->converged);
  // Symmetric: CN_α is 0.03 a degree.
  EXPECT_LT(std::abs(result->coefficients.CN), 1e-3);
}

}  // namespace
}  // namespace dynderiv::run
