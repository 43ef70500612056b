#include "solver/loads/wall_y_plus.h"

#include <algorithm>
#include <cmath>

namespace dynderiv::loads {

std::optional<WallYPlus> SummarizeWallYPlus(
    const flow::ResidualEvaluator& residual) {
  if (residual.viscous() == nullptr || residual.wall_faces().empty()) {
    return std::nullopt;
  }
  WallYPlus out;
  out.min = INFINITY;
  double area_sum = 0.0, weighted = 0.0;
  for (const auto& wall : residual.wall_faces()) {
    const double area = residual.block().Faces(wall.d).area[wall.face];
    out.min = std::min(out.min, wall.y_plus);
    out.max = std::max(out.max, wall.y_plus);
    weighted += area * wall.y_plus;
    area_sum += area;
  }
  out.mean = area_sum > 0.0 ? weighted / area_sum : 0.0;
  return out;
}

}  // namespace dynderiv::loads
