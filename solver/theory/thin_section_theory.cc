#include "solver/theory/thin_section_theory.h"

#include <cmath>

namespace dynderiv::theory {
namespace {

// Per-chord flat-plate derivatives with the lifting pressure
// ΔCp = (4/b)[α + q̂(ξ − h) − α̇̂·ξ/b_t²] (ξ = x/c): b is β (linear theory)
// or M (piston), and 1/b_t² the α̇ factor (1/β², or 0 for piston theory).
struct PerChord {
  double cm_alpha, cm_q, cm_alphadot, cn_alpha, cn_q, cn_alphadot;
};

PerChord FlatPlate(double b, double alphadot_factor, double h) {
  PerChord p;
  p.cn_alpha = 4.0 / b;
  p.cm_alpha = -(4.0 / b) * (0.5 - h);
  p.cn_q = (4.0 / b) * (0.5 - h);
  p.cm_q = -(4.0 / b) * (1.0 / 3.0 - h + h * h);
  p.cn_alphadot = -(2.0 / b) * alphadot_factor + 0.0;  // no "-0"
  p.cm_alphadot = (4.0 / b) * alphadot_factor * (1.0 / 3.0 - 0.5 * h);
  return p;
}

// Adds the derivatives scaled from (c, c × 1) to (Lref, Sref).
void AddScaled(TheoryEstimate& e, const PerChord& p, double chord,
               const ReferenceFrame& f) {
  const double force = chord / f.area;  // S = c per unit span
  const double moment = chord * chord / (f.area * f.length);
  const double rate = chord / f.length;  // q·c/V = (q·Lref/V)·(c/Lref)
  AddDerivative(e, "CN_alpha", p.cn_alpha * force, false);
  AddDerivative(e, "Cm_alpha", p.cm_alpha * moment, false);
  AddDerivative(e, "CN_q", p.cn_q * force * rate, true);
  AddDerivative(e, "Cm_q", p.cm_q * moment * rate, true);
  AddDerivative(e, "CN_alphadot", p.cn_alphadot * force * rate, true);
  AddDerivative(e, "Cm_alphadot", p.cm_alphadot * moment * rate, true);
  AddDerivative(e, "Cm_q_plus_alphadot",
                (p.cm_q + p.cm_alphadot) * moment * rate, true);
}

}  // namespace

TheoryEstimate LinearSupersonicEstimate(const ThinSection& s, double mach,
                                        double gamma,
                                        const ReferenceFrame& frame) {
  const double beta = std::sqrt(mach * mach - 1.0);
  PerChord p = FlatPlate(beta, 1.0 / (beta * beta), s.pivot_fraction);
  TheoryEstimate e;
  e.theory = "linear_supersonic";
  const double b2 = beta * beta, m4 = mach * mach * mach * mach;
  const double c2 = ((gamma + 1.0) * m4 - 4.0 * b2) / (4.0 * b2 * b2);
  switch (s.thickness) {
    case ThinSection::Thickness::kBiconvex:
      p.cm_alpha += (4.0 / 3.0) * c2 * s.thickness_ratio;
      e.notes.push_back("Busemann thickness couple on Cm_alpha (biconvex)");
      break;
    case ThinSection::Thickness::kDiamond:
      // The half-angle ε of a diamond is atan(t) for the double wedge of
      // thickness t with its shoulder at mid-chord.
      p.cm_alpha += c2 * std::atan(s.thickness_ratio);
      e.notes.push_back("Busemann thickness couple on Cm_alpha (diamond)");
      break;
    case ThinSection::Thickness::kNone:
      e.notes.push_back("flat plate: no thickness correction");
      break;
  }
  AddScaled(e, p, s.chord, frame);
  e.notes.push_back(
      "linearized supersonic theory, first order in the reduced frequency");
  return e;
}

TheoryEstimate PistonTheoryEstimate(const ThinSection& s, double mach,
                                    const ReferenceFrame& frame) {
  TheoryEstimate e;
  e.theory = "piston";
  AddScaled(e, FlatPlate(mach, 0.0, s.pivot_fraction), s.chord, frame);
  e.notes.push_back("first-order piston theory (flat plate, M >> 1)");
  return e;
}

}  // namespace dynderiv::theory
