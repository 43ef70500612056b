#include "solver/geometry/fin_set.h"

#include <cmath>
#include <numbers>

namespace dynderiv::geometry {

double FinSet::CentroidX() const {
  // The trapezoid as the strips of chord c(η) = c_r + (c_t − c_r)·η at
  // x_le(η) = x_le + η·s·tan Λ, η from 0 to 1: ∫(x_le + c/2)·c dη / ∫c dη.
  const double cr = chord, ct = TipChord(),
               shift = span * std::tan(leading_edge_sweep);
  const double area = 0.5 * (cr + ct);
  const double first =
      shift * (cr / 2.0 + (ct - cr) / 3.0) +
      0.5 * (cr * cr + cr * (ct - cr) + (ct - cr) * (ct - cr) / 3.0);
  return LeadingEdgeX() + first / area;
}

std::vector<double> FinRollAngles(const FinSet& fins) {
  std::vector<double> phi;
  for (int n = 0; n < fins.count; ++n) {
    phi.push_back((2.0 * n + (fins.cross ? 1.0 : 0.0)) * std::numbers::pi /
                  fins.count);
  }
  return phi;
}

}  // namespace dynderiv::geometry
