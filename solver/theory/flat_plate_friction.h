#ifndef DYNDERIV_SOLVER_THEORY_FLAT_PLATE_FRICTION_H_
#define DYNDERIV_SOLVER_THEORY_FLAT_PLATE_FRICTION_H_

namespace dynderiv::theory {

// Local skin friction of an incompressible flat plate at Re_x: laminar,
// Blasius's 0.664/√Re_x; turbulent, White's 0.455/ln²(0.06·Re_x) (Viscous
// Fluid Flow), which the 1/7-power law 0.027/Re_x^{1/7} of the y⁺ spacing
// calculators matches only near Re_x = 1e6 (15 % high at 1e5, 5 % at 1e7).
// REQUIRES: reynolds_x > 0.
double FlatPlateSkinFriction(double reynolds_x, bool turbulent);

// The first cell height, in reference lengths, whose y⁺ is `y_plus` on a
// flat plate of length Lref at the case's Re (freestream density and
// viscosity at the wall): Δs = y⁺/(Re·√(Cf/2)). A hot adiabatic wall's
// larger ν makes the true y⁺ smaller, so the estimate errs safe.
// REQUIRES: y_plus > 0, reynolds > 0.
double WallSpacingForYPlus(double y_plus, double reynolds, bool turbulent);

// Its inverse: the y⁺ a first cell height of `wall_spacing` reference
// lengths gives.
double YPlusOfWallSpacing(double wall_spacing, double reynolds, bool turbulent);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_FLAT_PLATE_FRICTION_H_
