#include "solver/theory/flat_plate_friction.h"

#include <cmath>

namespace dynderiv::theory {

double FlatPlateSkinFriction(double reynolds_x, bool turbulent) {
  if (!turbulent) return 0.664 / std::sqrt(reynolds_x);
  const double l = std::log(0.06 * reynolds_x);
  return 0.455 / (l * l);
}

double WallSpacingForYPlus(double y_plus, double reynolds, bool turbulent) {
  return y_plus / (reynolds *
                   std::sqrt(0.5 * FlatPlateSkinFriction(reynolds, turbulent)));
}

double YPlusOfWallSpacing(double wall_spacing, double reynolds,
                          bool turbulent) {
  return wall_spacing * reynolds *
         std::sqrt(0.5 * FlatPlateSkinFriction(reynolds, turbulent));
}

}  // namespace dynderiv::theory
