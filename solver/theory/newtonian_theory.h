#ifndef DYNDERIV_SOLVER_THEORY_NEWTONIAN_THEORY_H_
#define DYNDERIV_SOLVER_THEORY_NEWTONIAN_THEORY_H_

#include "solver/geometry/body_of_revolution.h"
#include "solver/theory/estimate.h"

namespace dynderiv::theory {

// Modified Newtonian theory (Lees 1955): Cp = Cp_max·sin²δ on the surface
// facing the relative wind and 0 in its shadow, with Cp_max the pitot
// pressure coefficient behind a normal shock (Rayleigh). For the rate
// derivatives the relative wind at each surface point includes the point's
// own velocity ω × (x − x_m) (the local-incidence form of e.g. Tobak &
// Wehrend, NACA TN 3788, 1956); Newtonian flow has no memory, so Cmα̇ = 0
// and Cmq + Cmα̇ = Cmq. The surface integrals are evaluated by quadrature
// and the derivatives by central differences about α = 0.
//
// REQUIRES: mach > 1, gamma in (1, 2].
TheoryEstimate NewtonianEstimate(const geometry::BodyOfRevolution& body,
                                 double mach, double gamma,
                                 const ReferenceFrame& frame);

// Pitot pressure coefficient behind a normal shock (Rayleigh's formula).
double StagnationPressureCoefficient(double mach, double gamma);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_NEWTONIAN_THEORY_H_
