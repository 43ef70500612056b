#include "solver/loads/wall_y_plus.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dynderiv::loads {
namespace {

std::optional<WallYPlus> Summarize(
    const std::vector<const flow::ResidualEvaluator*>& residuals) {
  WallYPlus out;
  out.min = INFINITY;
  double area_sum = 0.0, weighted = 0.0;
  bool any = false;
  for (const flow::ResidualEvaluator* residual : residuals) {
    if (residual->viscous() == nullptr) continue;
    for (const auto& wall : residual->wall_faces()) {
      const double area = residual->block().Faces(wall.d).area[wall.face];
      out.min = std::min(out.min, wall.y_plus);
      out.max = std::max(out.max, wall.y_plus);
      weighted += area * wall.y_plus;
      area_sum += area;
      any = true;
    }
  }
  if (!any) return std::nullopt;
  out.mean = area_sum > 0.0 ? weighted / area_sum : 0.0;
  return out;
}

}  // namespace

std::optional<WallYPlus> SummarizeWallYPlus(
    const flow::ResidualEvaluator& residual) {
  return Summarize({&residual});
}

std::optional<WallYPlus> SummarizeWallYPlus(const flow::MultiBlockFlow& flow) {
  std::vector<const flow::ResidualEvaluator*> residuals;
  for (int b = 0; b < flow.size(); ++b) residuals.push_back(&flow.residual(b));
  return Summarize(residuals);
}

}  // namespace dynderiv::loads
