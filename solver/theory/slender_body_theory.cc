#include "solver/theory/slender_body_theory.h"

#include <cmath>
#include <numbers>

#include "solver/numerics/gauss_legendre.h"

namespace dynderiv::theory {

TheoryEstimate SlenderBodyEstimate(const geometry::BodyOfRevolution& body,
                                   const ReferenceFrame& frame) {
  const double pi = std::numbers::pi;
  const double xm = frame.moment_x;
  // Q = ∫ S (x − x_m) dx taken along the meridian: the unit tangent is
  // the outward normal (n_x, n_r) turned clockwise, so dx/ds = n_r.
  const double first_moment = numerics::CompositeGaussLegendre5(
      0.0, body.ArcLength(), 400, [&](double s) {
        const geometry::MeridianPoint p = body.AtArc(s);
        return pi * p.r * p.r * (p.x - xm) * p.normal_r;
      });
  const double sb = pi * body.BaseRadius() * body.BaseRadius();
  const double volume = body.Volume();
  const double arm = body.BaseX() - xm;
  const double sref = frame.area, lref = frame.length;
  TheoryEstimate e;
  e.theory = "slender_body";
  AddDerivative(e, "CN_alpha", 2.0 * sb / sref, false);
  AddDerivative(e, "Cm_alpha", -2.0 * (arm * sb - volume) / (sref * lref),
                false);
  AddDerivative(e, "CN_q", 2.0 * sb * arm / (sref * lref), true);
  AddDerivative(e, "Cm_q",
                2.0 * (first_moment - sb * arm * arm) / (sref * lref * lref),
                true);
  AddDerivative(e, "CN_alphadot", 2.0 * volume / (sref * lref), true);
  AddDerivative(e, "Cm_alphadot", -2.0 * first_moment / (sref * lref * lref),
                true);
  AddDerivative(e, "Cm_q_plus_alphadot",
                -2.0 * sb * arm * arm / (sref * lref * lref), true);
  e.notes.push_back(
      "slender-body theory: no Mach-number dependence; best for slender "
      "pointed bodies at moderate supersonic Mach numbers");
  if (body.NoseRadius() > 0.0) {
    e.notes.push_back("slender-body theory ignores the blunt nose's bow shock");
  }
  return e;
}

}  // namespace dynderiv::theory
