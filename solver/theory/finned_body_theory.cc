#include "solver/theory/finned_body_theory.h"

#include <cmath>
#include <numbers>

#include "absl/strings/str_format.h"
#include "solver/theory/slender_body_theory.h"

namespace dynderiv::theory {

InterferenceFactors SlenderBodyInterference(double tau) {
  const double pi = std::numbers::pi;
  if (tau <= 0.0) return {1.0, 0.0};
  const double t2 = tau * tau, gap = 1.0 / tau - tau;
  const double k_wb =
      (2.0 / pi) *
      ((1.0 + t2 * t2) * (0.5 * std::atan(0.5 * gap) + pi / 4.0) -
       t2 * (gap + 2.0 * std::atan(tau))) /
      ((1.0 - tau) * (1.0 - tau));
  return {k_wb, (1.0 + tau) * (1.0 + tau) - k_wb};
}

RectangularWing RectangularWingTheory(double mach, double aspect_ratio) {
  const double beta = std::sqrt(mach * mach - 1.0);
  const double tip_loss = 1.0 / (2.0 * beta * aspect_ratio);
  return {4.0 / beta * (1.0 - tip_loss),
          (0.5 - 2.0 / 3.0 * tip_loss) / (1.0 - tip_loss)};
}

TheoryEstimate FinnedBodyEstimate(const geometry::BodyOfRevolution& body,
                                  const geometry::FinSet& fins, double mach,
                                  const ReferenceFrame& frame) {
  TheoryEstimate e = SlenderBodyEstimate(body, frame);
  e.theory = "slender_body_fins";
  e.notes.clear();
  const double radius = body.BaseRadius();
  const double tau = radius / (radius + fins.span);
  const InterferenceFactors k = SlenderBodyInterference(tau);
  const double aspect = 2.0 * fins.span / fins.chord;
  const double beta = std::sqrt(mach * mach - 1.0);
  const RectangularWing wing = RectangularWingTheory(mach, aspect);
  // N panels, N/4 planar pairs, each pair a wing of area 2·c·s.
  const double pairs = fins.count / 4.0;
  const double cn_alpha = (k.wing_in_body + k.body_by_wing) * wing.cn_alpha *
                          pairs * 2.0 * fins.chord * fins.span / frame.area;
  const double x_cp =
      fins.LeadingEdgeX() + wing.centre_of_pressure * fins.chord;
  const double arm = (x_cp - frame.moment_x) / frame.length;
  for (auto& d : e.derivatives) {
    if (d.name == "CN_alpha") d.value += cn_alpha;
    if (d.name == "Cm_alpha") d.value -= cn_alpha * arm;
    if (d.name == "CN_q") d.value += cn_alpha * arm;
    if (d.name == "Cm_q" || d.name == "Cm_q_plus_alphadot") {
      d.value -= cn_alpha * arm * arm;
    }
  }
  e.notes.push_back(absl::StrFormat(
      "body: slender-body theory; fins: linear supersonic theory of the "
      "panels joined (aspect ratio %.3g, beta*A = %.3g) with slender-body "
      "interference K_W(B) = %.3f, K_B(W) = %.3f; quasi-steady fin damping, "
      "fin Cm_alphadot neglected",
      aspect, beta * aspect, k.wing_in_body, k.body_by_wing));
  if (fins.trailing_edge_x >= body.BaseX()) {
    e.notes.push_back(
        "the fins end at the base: the slender-body carry-over K_B(W) "
        "assumes an afterbody behind them and overstates the load there");
  }
  if (beta * aspect < 1.0) {
    e.notes.push_back(
        "beta*A < 1: the panels' tip Mach cones cross and the wing formula "
        "is outside its range");
  }
  return e;
}

}  // namespace dynderiv::theory
