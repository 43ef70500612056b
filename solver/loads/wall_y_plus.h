#ifndef DYNDERIV_SOLVER_LOADS_WALL_Y_PLUS_H_
#define DYNDERIV_SOLVER_LOADS_WALL_Y_PLUS_H_

#include <optional>

#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"

namespace dynderiv::loads {

// y⁺ of the first cell over the walls (ResidualEvaluator::WallFace): the
// number a RANS grid is judged by (y⁺ ≤ 1 for Spalart–Allmaras to the
// wall), and a laminar one's wall resolution.
struct WallYPlus {
  double min = 0.0;
  double mean = 0.0;  // weighted by face area
  double max = 0.0;
};

// Over the wall faces of the last residual evaluation; none for Euler
// (no viscous model) or a grid without walls.
std::optional<WallYPlus> SummarizeWallYPlus(
    const flow::ResidualEvaluator& residual);
// Over the walls of every block.
std::optional<WallYPlus> SummarizeWallYPlus(const flow::MultiBlockFlow& flow);

}  // namespace dynderiv::loads

#endif  // DYNDERIV_SOLVER_LOADS_WALL_Y_PLUS_H_
