// Verification rung 4: a sharp cone at zero incidence against the exact
// conical (Taylor–Maccoll) solution, computed here for the test's own Mach
// number and cone angle. The case goes through the case-spec path a user
// takes: spec → grid → steady LU-SGS → loads.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "solver/grid/structured_block.h"
#include "solver/run/flow_fields.h"
#include "solver/run/steady_run.h"
#include "solver/spec/flow_setup.h"
#include "tests/support/resolve_for_test.h"

namespace dynderiv {
namespace {

constexpr double kGamma = 1.4;

// Taylor & Maccoll (Proc. R. Soc. A 139, 1933): V_r'' from the conical
// equations, velocities scaled by the maximum speed; integrated by RK4 from
// the shock (θ = β) inward until V_θ = 0, which gives the cone angle.
struct ConeSolution {
  double cone_angle;
  double surface_cp;
};

ConeSolution IntegrateFromShock(double mach, double beta) {
  const double g = kGamma;
  const double m1n = mach * std::sin(beta);
  const double m2n2 =
      (1 + 0.5 * (g - 1) * m1n * m1n) / (g * m1n * m1n - 0.5 * (g - 1));
  const double delta = std::atan(2 / std::tan(beta) * (m1n * m1n - 1) /
                                 (mach * mach * (g + std::cos(2 * beta)) + 2));
  const double m2 = std::sqrt(m2n2) / std::sin(beta - delta);
  const double p2 = 1 + 2 * g / (g + 1) * (m1n * m1n - 1);  // p2/p1
  const double v2 = 1.0 / std::sqrt(2.0 / ((g - 1) * m2 * m2) + 1.0);
  double vr = v2 * std::cos(beta - delta), vt = -v2 * std::sin(beta - delta);
  auto rhs = [g](double theta, double r, double t, double* dr, double* dt) {
    const double a = 0.5 * (g - 1) * (1 - r * r - t * t);
    *dr = t;
    *dt = (a * (2 * r + t / std::tan(theta)) - r * t * t) / (t * t - a);
  };
  double theta = beta;
  const double h = -1e-5;
  while (vt < 0.0) {
    double k1r, k1t, k2r, k2t, k3r, k3t, k4r, k4t;
    rhs(theta, vr, vt, &k1r, &k1t);
    rhs(theta + h / 2, vr + h / 2 * k1r, vt + h / 2 * k1t, &k2r, &k2t);
    rhs(theta + h / 2, vr + h / 2 * k2r, vt + h / 2 * k2t, &k3r, &k3t);
    rhs(theta + h, vr + h * k3r, vt + h * k3t, &k4r, &k4t);
    const double nr = vr + h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    const double nt = vt + h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    if (nt >= 0.0) {  // interpolate the zero crossing
      theta += h * (-vt) / (nt - vt);
      vr += (nr - vr) * (-vt) / (nt - vt);
      break;
    }
    vr = nr;
    vt = nt;
    theta += h;
  }
  const double mc2 = 2.0 / (g - 1) * vr * vr / (1 - vr * vr);
  const double pc =
      p2 * std::pow((1 + 0.5 * (g - 1) * m2 * m2) / (1 + 0.5 * (g - 1) * mc2),
                    g / (g - 1));
  return {theta, 2.0 / (g * mach * mach) * (pc - 1.0)};
}

// The weak-shock solution for a given cone angle, by bisection on β: the
// shock angle and the surface Cp.
struct ConicalFlow {
  double shock_angle;
  double surface_cp;
};
ConicalFlow TaylorMaccoll(double mach, double cone_angle) {
  double lo = std::asin(1.0 / mach) + 1e-6, hi = lo + 0.6;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (IntegrateFromShock(mach, mid).cone_angle < cone_angle ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  return {beta, IntegrateFromShock(mach, beta).surface_cp};
}
double TaylorMaccollCp(double mach, double cone_angle) {
  return TaylorMaccoll(mach, cone_angle).surface_cp;
}

// The shock's polar angle from the apex in a computed conical flow: the
// cells between 40 % and 80 % of the length binned by polar angle, and the
// outermost angle where the bins' mean pressure crosses halfway from the
// freestream to the exact post-shock value.
double ComputedShockAngle(const grid::StructuredBlock& block,
                          const run::FlowFields& fields, double length,
                          double p_free, double p_shock) {
  constexpr double kBin = 0.1 * M_PI / 180;
  std::map<int, std::pair<double, int>> bins;  // bin → (sum of p, count)
  const int ni = block.ni() - 1, nj = block.nj() - 1, nk = block.nk() - 1;
  for (int k = 0; k < nk; ++k) {
    for (int j = 0; j < nj; ++j) {
      for (int i = 0; i < ni; ++i) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int corner = 0; corner < 8; ++corner) {
          c += block.Point(i + (corner & 1), j + (corner >> 1 & 1),
                           k + (corner >> 2 & 1));
        }
        c /= 8.0;
        if (c.x() < 0.4 * length || c.x() > 0.8 * length) continue;
        const double phi = std::atan2(std::hypot(c.y(), c.z()), c.x());
        auto& bin = bins[static_cast<int>(phi / kBin)];
        bin.first += fields.pressure[i + int64_t{ni} * (j + int64_t{nj} * k)];
        ++bin.second;
      }
    }
  }
  const double p_mid = 0.5 * (p_free + p_shock);
  double outer_phi = 0.0, outer_p = p_free;
  for (auto it = bins.rbegin(); it != bins.rend(); ++it) {
    const double phi = (it->first + 0.5) * kBin;
    const double p = it->second.first / it->second.second;
    if (p > p_mid) {
      if (outer_phi == 0.0) return phi;
      return phi + (outer_phi - phi) * (p - p_mid) / (p - outer_p);
    }
    outer_phi = phi;
    outer_p = p;
  }
  return 0.0;
}

v1::CaseSpec Cone(int axial, int circumferential, int normal, double mach = 2.0,
                  double drop = 6.0) {
  v1::CaseSpec spec;
  spec.set_name("cone");
  spec.mutable_geometry()->mutable_sharp_cone()->set_half_angle_deg(10.0);
  spec.mutable_geometry()->mutable_sharp_cone()->set_length(1.0);
  auto* g = spec.mutable_grid();
  g->set_axial(axial);
  g->set_circumferential(circumferential);
  g->set_normal(normal);
  g->set_half_body(true);
  g->set_wall_spacing(0.02);
  g->set_growth_limit(1.2);
  spec.mutable_flow()->set_mach(mach);
  spec.mutable_numerics()->set_cfl(10.0);
  spec.mutable_numerics()->set_steady_residual_drop(drop);
  spec.mutable_numerics()->set_steady_max_iterations(800);
  return spec;
}

TEST(TaylorMaccollTest, ConeSurfacePressureAndAxialForce) {
  const ConicalFlow conical = TaylorMaccoll(2.0, 10.0 * M_PI / 180.0);
  const double exact = conical.surface_cp;
  // The oblique-shock pressure behind the exact shock (ρ∞ V∞² units).
  const double p_free = 1.0 / (kGamma * 4.0);
  const double m_normal = 2.0 * std::sin(conical.shock_angle);
  const double p_shock =
      p_free * (1 + 2 * kGamma / (kGamma + 1) * (m_normal * m_normal - 1));
  // Independent check of the ODE solver: the NACA 1135 chart gives a
  // surface Cp of about 0.1 at M = 2, 10°.
  EXPECT_NEAR(exact, 0.1, 0.01);
  double error[2], shock_error[2];
  const int sizes[2][3] = {{12, 8, 16}, {32, 24, 32}};
  for (int level = 0; level < 2; ++level) {
    auto setup = test::ResolvedFlow(
        Cone(sizes[level][0], sizes[level][1], sizes[level][2]));
    ASSERT_TRUE(setup.ok()) << setup.status();
    auto result = run::RunSteady(*setup);
    ASSERT_TRUE(result.ok()) << result.status();
    // Surface Cp over the middle of the cone (conical flow: uniform),
    // away from the tip and the base.
    const double length = 1.0 / setup->reference_length;
    double sum = 0.0;
    int count = 0;
    for (const auto& w : result->wall) {
      if (w.centre.x() < 0.4 * length || w.centre.x() > 0.8 * length) continue;
      sum += w.cp;
      ++count;
    }
    ASSERT_GT(count, 0);
    error[level] = std::abs(sum / count / exact - 1.0);
    // CA referred to the base area is the surface Cp of a sharp cone.
    // Measured 2026-12-16: 0.04 % (coarse), 0.08 % (fine).
    EXPECT_NEAR(result->coefficients.CA, exact, 0.002 * exact);
    std::printf(
        "level %d: surface Cp %.5f, CA %.5f vs Taylor-Maccoll %.5f "
        "(%.2f %%), %d its, %.1f orders\n",
        level, sum / count, result->coefficients.CA, exact, 100 * error[level],
        result->convergence.iterations, result->convergence.orders_dropped);
    // Cp is converged long before: the coarse grids' residual can stall
    // in minmod's switching at the shock a few orders down.
    EXPECT_GT(result->convergence.orders_dropped, 4.0);
    // The grid is mirror-exact about z = 0: no normal force at α = 0.
    EXPECT_NEAR(result->coefficients.CN, 0.0, 1e-6);
    EXPECT_NEAR(result->coefficients.Cm, 0.0, 1e-6);
    shock_error[level] =
        ComputedShockAngle(setup->grid.grid.blocks[0], result->fields[0],
                           length, p_free, p_shock) -
        conical.shock_angle;
    std::printf("level %d: shock angle %.3f deg vs Taylor-Maccoll %.3f deg\n",
                level, (conical.shock_angle + shock_error[level]) * 180 / M_PI,
                conical.shock_angle * 180 / M_PI);
  }
  // The shock stands where the exact conical solution puts it (31.2° at
  // Mach 2, 10°; the Mach angle is 30°), nearer on the finer grid.
  // Measured 2026-12-16: +0.66° (coarse), +0.42° (fine; the captured
  // shock's halfway point sits on its outer side); the bar is twice that.
  EXPECT_NEAR(conical.shock_angle * 180 / M_PI, 31.2, 0.1);
  EXPECT_LT(std::abs(shock_error[1]) * 180 / M_PI, 0.85);
  EXPECT_LT(std::abs(shock_error[1]), std::abs(shock_error[0]));
  // Measured 2026-12-16: 2.85 % (coarse), 0.19 % (fine).
  EXPECT_LT(error[1], 0.004);
  EXPECT_LT(error[1], error[0]);
}

// The convergence requirement: the Mach 2.5 sharp cone converges
// eight orders within 600 LU-SGS iterations (NND, CFL 10).
TEST(SteadyConvergenceTest, SharpConeAtMach2point5EightOrdersIn600) {
  auto setup = test::ResolvedFlow(Cone(32, 24, 32, 2.5, 8.0));
  ASSERT_TRUE(setup.ok()) << setup.status();
  auto result = run::RunSteady(*setup);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_TRUE(result->convergence.converged);
  EXPECT_GE(result->convergence.orders_dropped, 8.0);
  EXPECT_LE(result->convergence.iterations, 600);
  EXPECT_NEAR(result->coefficients.CA, TaylorMaccollCp(2.5, 10 * M_PI / 180),
              0.01 * result->coefficients.CA);
}

// Threads share the work, never the arithmetic: one and two threads give
// the same bits.
TEST(SteadyConvergenceTest, ResultIsIndependentOfTheThreadCount) {
  v1::CaseSpec spec = Cone(12, 8, 16, 2.5, 3.0);
  spec.mutable_flow()->set_alpha_deg(4.0);
  double ca[2], cn[2], cm[2];
  int iterations[2];
  for (int threads = 1; threads <= 2; ++threads) {
    spec.mutable_numerics()->set_threads(threads);
    auto setup = test::ResolvedFlow(spec);
    ASSERT_TRUE(setup.ok()) << setup.status();
    auto result = run::RunSteady(*setup);
    ASSERT_TRUE(result.ok()) << result.status();
    ca[threads - 1] = result->coefficients.CA;
    cn[threads - 1] = result->coefficients.CN;
    cm[threads - 1] = result->coefficients.Cm;
    iterations[threads - 1] = result->convergence.iterations;
  }
  EXPECT_EQ(iterations[0], iterations[1]);
  EXPECT_EQ(ca[0], ca[1]);
  EXPECT_EQ(cn[0], cn[1]);
  EXPECT_EQ(cm[0], cm[1]);
  EXPECT_GT(cn[0], 0.0);  // α > 0 gives a positive normal force
}

}  // namespace
}  // namespace dynderiv
