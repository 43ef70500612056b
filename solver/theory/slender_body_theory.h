#ifndef DYNDERIV_SOLVER_THEORY_SLENDER_BODY_THEORY_H_
#define DYNDERIV_SOLVER_THEORY_SLENDER_BODY_THEORY_H_

#include "solver/geometry/body_of_revolution.h"
#include "solver/theory/estimate.h"

namespace dynderiv::theory {

// Slender-body theory for a pointed body of revolution (Munk 1924; unsteady
// form as in Nielsen, "Missile Aerodynamics", 1960, ch. 3): the normal force
// per unit length is ρ(∂/∂t + V∂/∂x)[S(x)·w(x, t)] with the local normal
// velocity w = V·α + q·(x − x_m), independent of Mach number. With the base
// area S_b, the volume V and the first moment Q = ∫S·(x − x_m)dx about the
// moment centre x_m, per Sref and Lref:
//   CNα = 2 S_b/Sref,  Cmα = −2[(L − x_m)·S_b − V]/(Sref·Lref),
//   CNq = 2 S_b (L − x_m)/(Sref·Lref),  Cmq = 2[Q − S_b (L −
//   x_m)²]/(Sref·Lref²), CNα̇ = 2V/(Sref·Lref),  Cmα̇ = −2Q/(Sref·Lref²), Cmq +
//   Cmα̇ = −2 S_b (L − x_m)²/(Sref·Lref²).
// (L is measured from the nose: x runs from NoseX to BaseX.)
TheoryEstimate SlenderBodyEstimate(const geometry::BodyOfRevolution& body,
                                   const ReferenceFrame& frame);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_SLENDER_BODY_THEORY_H_
