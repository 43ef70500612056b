#include "solver/geometry/fin_set.h"

#include <numbers>

namespace dynderiv::geometry {

std::vector<double> FinRollAngles(const FinSet& fins) {
  std::vector<double> phi;
  for (int n = 0; n < fins.count; ++n) {
    phi.push_back((2.0 * n + (fins.cross ? 1.0 : 0.0)) * std::numbers::pi /
                  fins.count);
  }
  return phi;
}

}  // namespace dynderiv::geometry
