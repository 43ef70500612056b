// The engineering estimates against closed forms derived independently:
// slender-body integrals of a cone by hand, the Newtonian cone (every
// pressure force of a ring passes through one axis point), the limits of
// linear supersonic theory, and the pitot pressure of a normal shock.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "solver/geometry/analytic_bodies.h"
#include "solver/numerics/gauss_legendre.h"
#include "solver/theory/finned_body_theory.h"
#include "solver/theory/newtonian_theory.h"
#include "solver/theory/slender_body_theory.h"
#include "solver/theory/thin_section_theory.h"

namespace dynderiv::theory {
namespace {

constexpr double kPi = std::numbers::pi;

std::map<std::string, double> ByName(const TheoryEstimate& e) {
  std::map<std::string, double> m;
  for (const auto& d : e.derivatives) m[d.name] = d.value;
  return m;
}

TEST(SlenderBodyTest, ConeMatchesHandIntegrals) {
  const double delta = 10.0 * kPi / 180.0, length = 2.0;
  auto cone = geometry::MakeSharpCone({delta * 180.0 / kPi, length});
  ASSERT_TRUE(cone.ok()) << cone.status();
  const double radius = length * std::tan(delta);
  const double d = 2.0 * radius;
  ReferenceFrame f{d, kPi * d * d / 4.0, 0.6 * length};
  const auto sbt = ByName(SlenderBodyEstimate(**cone, f));
  // S(x) = π tan²δ x²: V = S_b L/3, Q = S_b L (L/4 − x_m/3).
  const double sb = kPi * radius * radius, xm = f.moment_x;
  const double volume = sb * length / 3.0;
  const double q = sb * length * (length / 4.0 - xm / 3.0);
  EXPECT_NEAR(sbt.at("CN_alpha"), 2.0, 1e-12);
  EXPECT_NEAR(sbt.at("Cm_alpha"),
              -2.0 * ((length - xm) * sb - volume) / (f.area * d), 1e-9);
  EXPECT_NEAR(sbt.at("Cm_alphadot"), -2.0 * q / (f.area * d * d), 1e-9);
  EXPECT_NEAR(sbt.at("Cm_q_plus_alphadot"),
              sbt.at("Cm_q") + sbt.at("Cm_alphadot"), 1e-9);
  // The centre of pressure of a slender cone is at 2L/3: Cmα vanishes
  // there.
  f.moment_x = 2.0 * length / 3.0;
  EXPECT_NEAR(ByName(SlenderBodyEstimate(**cone, f)).at("Cm_alpha"), 0.0, 1e-9);
}

TEST(NewtonianTest, ConeLoadsAndCentreOfPressure) {
  const double delta = 12.0 * kPi / 180.0, length = 1.0;
  auto cone = geometry::MakeSharpCone({delta * 180.0 / kPi, length});
  ASSERT_TRUE(cone.ok()) << cone.status();
  const double radius = length * std::tan(delta);
  ReferenceFrame f{2 * radius, kPi * radius * radius, 0.0};
  const double mach = 6.0, gamma = 1.4;
  const auto n = ByName(NewtonianEstimate(**cone, mach, gamma, f));
  const double cp_max = StagnationPressureCoefficient(mach, gamma);
  // Cp = Cp_max (sinδ cosα − cosδ sinα cosφ)² integrated: CNα = Cp_max cos²δ
  // per base area.
  const double c2 = std::cos(delta) * std::cos(delta);
  EXPECT_NEAR(n.at("CN_alpha"), cp_max * c2, 2e-4 * cp_max);
  // The normal at (x, x tanδ) meets the axis at x/cos²δ; the normal force
  // grows like x, so about the apex Cmα = −CNα·(2L/3)/cos²δ / Lref.
  EXPECT_NEAR(n.at("Cm_alpha"),
              -n.at("CN_alpha") * (2.0 * length / 3.0) / c2 / f.length,
              2e-4 * std::abs(n.at("Cm_alpha")));
  // Newtonian flow has no memory: the damping is Cmq alone, and about
  // the apex the whole body lies aft, so the rate damps (Cmq < 0).
  EXPECT_EQ(n.at("Cm_q_plus_alphadot"), n.at("Cm_q"));
  EXPECT_LT(n.at("Cm_q"), 0.0);
  // On the cone a pitch rate q about the apex makes the impact angle
  // sinδ − (q/Lref)·x·cosφ/cosδ, a local incidence q·x/(Lref cos²δ): the
  // α integrals weighted by x once more give CNq = CNα·2L/(3 cos²δ Lref)
  // and Cmq = Cmα·3L/(4 cos²δ Lref).
  EXPECT_NEAR(n.at("CN_q"),
              n.at("CN_alpha") * 2.0 * length / (3.0 * c2 * f.length),
              2e-4 * std::abs(n.at("CN_q")));
  EXPECT_NEAR(n.at("Cm_q"),
              n.at("Cm_alpha") * 3.0 * length / (4.0 * c2 * f.length),
              2e-4 * std::abs(n.at("Cm_q")));
}

TEST(NewtonianTest, PitotPressureLimits) {
  // M → ∞: Cp_max → ((γ+1)²/(4γ))^{γ/(γ−1)}·4/(γ+1) = 1.8394 for γ = 1.4.
  EXPECT_NEAR(StagnationPressureCoefficient(1e4, 1.4), 1.8394, 1e-4);
  // M = 1: the isentropic stagnation value (2/γ)((1+(γ−1)/2)^{γ/(γ−1)} − 1).
  const double g = 1.4;
  EXPECT_NEAR(
      StagnationPressureCoefficient(1.0, g),
      (2.0 / g) * (std::pow(1.0 + 0.5 * (g - 1.0), g / (g - 1.0)) - 1.0),
      1e-12);
}

TEST(ThinSectionTest, LinearTheoryFormulasAndPistonLimit) {
  ThinSection s;
  s.pivot_fraction = 0.5;
  ReferenceFrame f{1.0, 1.0, 0.5};
  const double mach = 2.0, beta = std::sqrt(3.0);
  const auto lin = ByName(LinearSupersonicEstimate(s, mach, 1.4, f));
  // About mid-chord the lift acts at the pivot: no static moment.
  EXPECT_NEAR(lin.at("Cm_alpha"), 0.0, 1e-15);
  EXPECT_NEAR(lin.at("Cm_q"), -(4.0 / beta) / 12.0, 1e-14);
  EXPECT_NEAR(lin.at("Cm_alphadot"), (4.0 / (beta * beta * beta)) / 12.0,
              1e-14);
  // Moving the pivot by Δh: Cmα changes by −CNα·Δh (the lever arm).
  s.pivot_fraction = 0.25;
  f.moment_x = 0.25;
  const auto quarter = ByName(LinearSupersonicEstimate(s, mach, 1.4, f));
  EXPECT_NEAR(quarter.at("Cm_alpha"), lin.at("Cm_alpha") - 0.25 * 4.0 / beta,
              1e-14);
  // Piston theory is the M → ∞ limit: M·Cm of linear theory tends to it.
  const double big = 300.0;
  const auto far = ByName(LinearSupersonicEstimate(s, big, 1.4, f));
  const auto piston = ByName(PistonTheoryEstimate(s, big, f));
  for (const char* name : {"Cm_alpha", "Cm_q", "CN_alpha", "CN_q"}) {
    EXPECT_NEAR(far.at(name) / piston.at(name), 1.0, 1e-4) << name;
  }
  EXPECT_EQ(piston.at("Cm_alphadot"), 0.0);
}

TEST(ThinSectionTest, ScalesToAnotherReferenceLength) {
  ThinSection s;
  s.chord = 2.0;
  s.pivot_fraction = 0.25;
  const auto per_chord =
      ByName(LinearSupersonicEstimate(s, 2.0, 1.4, {2.0, 2.0, 0.5}));
  const auto per_unit =
      ByName(LinearSupersonicEstimate(s, 2.0, 1.4, {1.0, 1.0, 0.5}));
  // Cm = M/(q S L): S and L halve → ×4; the rate per q·L/V halves → ×2.
  EXPECT_NEAR(per_unit.at("Cm_alpha"), 4.0 * per_chord.at("Cm_alpha"), 1e-12);
  EXPECT_NEAR(per_unit.at("Cm_q"), 8.0 * per_chord.at("Cm_q"), 1e-12);
}

}  // namespace
}  // namespace dynderiv::theory

namespace dynderiv::theory {
namespace {

// K_W(B) against slender-body theory's own integral: the body of radius a
// with panels to s_m maps by W = σ + a²/σ onto a slit of half-width s' =
// s_m + a²/s_m, whose cross-flow potential jumps by 2Vα√(s'² − W²) across
// the panels; their lift ρV∫Δφ dy over the slender wing of the panels
// joined, πρV²α(s_m − a)².
TEST(FinnedBodyTheoryTest, InterferenceFactorMatchesTheCrossFlowIntegral) {
  for (double tau : {0.1, 1.0 / 3.0, 0.5, 0.8}) {
    const double a = tau, sm = 1.0, slit = sm + a * a / sm;
    // y = s_m − u²: the square-root end becomes smooth.
    const double panels = numerics::CompositeGaussLegendre5(
        0.0, std::sqrt(sm - a), 200, [&](double u) {
          const double y = sm - u * u, w = y + a * a / y;
          return 2.0 * u * 4.0 * std::sqrt(std::max(0.0, slit * slit - w * w));
        });
    const double k_wb = panels / (std::numbers::pi * (sm - a) * (sm - a));
    const InterferenceFactors k = SlenderBodyInterference(tau);
    EXPECT_NEAR(k.wing_in_body, k_wb, 1e-6) << "tau " << tau;
  }
  EXPECT_DOUBLE_EQ(SlenderBodyInterference(0.0).wing_in_body, 1.0);
}

// The rectangular wing's tip-cone loss and centre of pressure against a
// direct integration of linear theory's tip-cone load (the load within the
// cone from the leading-edge tip is (2/π)·asin√(t) of the two-dimensional
// one, t the conical coordinate from the tip edge (t = 0) to the cone (1)).
TEST(FinnedBodyTheoryTest, RectangularWingMatchesTheTipConeIntegral) {
  const double mach = 2.375, aspect = 2.0, beta = std::sqrt(mach * mach - 1);
  // One panel of span 1, chord 1 (A = 2 joined): the cone reaches 1/β
  // inboard at the trailing edge. Load per 2-D load, integrated over x and
  // the conical coordinate t = β·(distance from the tip)/x.
  double load = 0.0, moment = 0.0;
  const int n = 400;
  for (int a = 0; a < n; ++a) {
    const double x = (a + 0.5) / n;
    for (int b = 0; b < n; ++b) {
      const double y = (b + 0.5) / n;  // from the tip inboard
      const double t = beta * y / x;
      const double p =
          t >= 1.0 ? 1.0 : 2.0 / std::numbers::pi * std::asin(std::sqrt(t));
      load += p / (n * n);
      moment += p * x / (n * n);
    }
  }
  const RectangularWing w = RectangularWingTheory(mach, aspect);
  EXPECT_NEAR(w.cn_alpha, 4.0 / beta * load, 2e-3 * w.cn_alpha);
  EXPECT_NEAR(w.centre_of_pressure, moment / load, 2e-3);
}

// The Basic Finner (d = 1, CG at 5.5 calibers) at Mach 2.375 against the
// range (Dupuis & Hathaway 1997): an engineering estimate, within 25 % on
// CNα and Cmα and within 15 % on the damping sum (per q·d/V; the range's
// −306.5 per q·d/(2V) is −153 per q·d/V).
TEST(FinnedBodyTheoryTest, BasicFinnerNearTheRangeValues) {
  auto body = geometry::MakeConeCylinder({.diameter = 1.0,
                                          .nose_length_calibers = 2.84,
                                          .total_length_calibers = 10.0});
  ASSERT_TRUE(body.ok());
  geometry::FinSet fins{
      .count = 4, .chord = 1.0, .span = 1.0, .trailing_edge_x = 10.0};
  ReferenceFrame f{1.0, kPi / 4.0, 5.5};
  const auto e = ByName(FinnedBodyEstimate(**body, fins, 2.375, f));
  EXPECT_NEAR(e.at("CN_alpha") / 10.52, 1.0, 0.25);
  EXPECT_NEAR(e.at("Cm_alpha") / -18.904, 1.0, 0.25);
  EXPECT_NEAR(e.at("Cm_q_plus_alphadot") / (-306.5 / 2.0), 1.0, 0.15);
  // "×" and "+" are alike in linear theory.
  fins.cross = true;
  EXPECT_DOUBLE_EQ(
      ByName(FinnedBodyEstimate(**body, fins, 2.375, f)).at("CN_alpha"),
      e.at("CN_alpha"));
}

// A trapezoid's area and centroid against a direct quadrature of its strips,
// and the swept panel's slope: a rectangle through the swept formula is the
// rectangular wing's (the tip loss at the tip chord is the rectangle's),
// sweep and taper move the centre of pressure to the centroid, and a
// leading edge behind its Mach line takes slender-wing theory's πA/2.
TEST(FinnedBodyTheoryTest, SweptPanelsFromTheirPlanform) {
  geometry::FinSet fins{.count = 4,
                        .chord = 1.0,
                        .span = 0.8,
                        .trailing_edge_x = 9.5,
                        .tip_chord = 0.6,
                        .leading_edge_sweep = 40.0 * kPi / 180.0};
  double area = 0.0, moment = 0.0;
  const int n = 2000;
  for (int a = 0; a < n; ++a) {
    const double h = (a + 0.5) / n * fins.span;  // height above the root
    const double le =
        fins.LeadingEdgeX() + h * std::tan(fins.leading_edge_sweep);
    const double c =
        fins.chord + (fins.TipChord() - fins.chord) * h / fins.span;
    area += c * fins.span / n;
    moment += c * (le + 0.5 * c) * fins.span / n;
  }
  EXPECT_NEAR(fins.PlanformArea(), area, 1e-9);
  EXPECT_NEAR(fins.CentroidX(), moment / area, 1e-6);

  geometry::FinSet rectangle{
      .count = 4, .chord = 1.0, .span = 1.0, .trailing_edge_x = 10.0};
  rectangle.leading_edge_sweep = 1e-9;  // not Rectangular(): the swept path
  const PanelWing swept = SweptPanelTheory(rectangle, 2.375);
  EXPECT_NEAR(swept.cn_alpha, RectangularWingTheory(2.375, 2.0).cn_alpha, 1e-9);
  EXPECT_NEAR(swept.centre_of_pressure_x, 9.5, 1e-9);

  const PanelWing trapezoid = SweptPanelTheory(fins, 2.375);
  EXPECT_NE(trapezoid.note.find("supersonic leading"), std::string::npos);
  // At Mach 1.2, β·cot 40° = 0.79: subsonic leading edges.
  const PanelWing slender = SweptPanelTheory(fins, 1.2);
  const double aspect = std::pow(2.0 * fins.span, 2) / (2.0 * area);
  EXPECT_NEAR(slender.cn_alpha, kPi / 2.0 * aspect, 1e-6);
  EXPECT_NE(slender.note.find("subsonic leading"), std::string::npos);
}

}  // namespace
}  // namespace dynderiv::theory
