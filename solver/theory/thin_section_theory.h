#ifndef DYNDERIV_SOLVER_THEORY_THIN_SECTION_THEORY_H_
#define DYNDERIV_SOLVER_THEORY_THIN_SECTION_THEORY_H_

#include "solver/theory/estimate.h"

namespace dynderiv::theory {

// A thin section for the linear theories: the chord, the pivot as a
// fraction h of the chord from the leading edge, and the thickness that
// enters at second order.
struct ThinSection {
  enum class Thickness { kNone, kDiamond, kBiconvex };
  double chord = 1.0;
  double pivot_fraction = 0.25;  // h = x_m / c
  Thickness thickness = Thickness::kNone;
  double thickness_ratio = 0.0;  // t/c
};

// Linearized supersonic theory of a flat plate oscillating slowly in
// pitch about x_m = h·c (Ackeret lifting pressure with the first-order
// frequency terms, Miles, "The Potential Theory of Unsteady Supersonic
// Flow", 1959; DESIGN.md rung 5), β = √(M² − 1), per chord:
//   Cmα = −(4/β)(½ − h),  Cmq = −(4/β)(⅓ − h + h²),
//   Cmα̇ = (4/β³)(⅓ − h/2),  CNα = 4/β,  CNq = (4/β)(½ − h),  CNα̇ = −2/β³,
// plus Busemann's second-order thickness couple on Cmα, +(4/3)·C2·t for a
// biconvex section and +C2·ε for a diamond of half-angle ε, with
// C2 = ((γ+1)M⁴ − 4β²)/(4β⁴). Converted to Lref and Sref of `frame`
// (section Sref per unit span).
// REQUIRES: mach > 1.
TheoryEstimate LinearSupersonicEstimate(const ThinSection& section, double mach,
                                        double gamma,
                                        const ReferenceFrame& frame);

// First-order piston theory (Lighthill 1953; Ashley & Zartarian 1956), the
// M → ∞ limit of the above: β → M and no α̇ terms, ΔCp = (4/M)·w/V.
// REQUIRES: mach > 1.
TheoryEstimate PistonTheoryEstimate(const ThinSection& section, double mach,
                                    const ReferenceFrame& frame);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_THIN_SECTION_THEORY_H_
