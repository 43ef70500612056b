#ifndef DYNDERIV_SOLVER_FLOW_SHOCK_SENSOR_H_
#define DYNDERIV_SOLVER_FLOW_SHOCK_SENSOR_H_

#include <vector>

#include "solver/flow/flow_block.h"

namespace dynderiv::flow {

// Where Roe's flux takes Rusanov's instead (SchemeOptions::carbuncle_fix):
// a weight from 0 to 1 per cell, the product of two smoothsteps,
//   * of the pressure sensor of Jameson, Schmidt & Turkel (AIAA 81-1259),
//     ν = (Σ_d ν_d²)^½ with ν_d = |p₊ − 2p + p₋| / (p₊ + 2p + p₋) along
//     each index direction, from 0 at ν = kOnset to 1 at kFull: O(h²)
//     where the pressure is smooth, O(1) in a captured shock;
//   * of the compression across the cell, −(∇·u)·h/√(p/ρ) with h = V^⅓,
//     from 0 at none to 1 at kCompression: a shock compresses, while an
//     under-resolved expansion, which ν alone takes for a shock (the blunt
//     cone's sphere–cone junction on 32 stations: ν above kFull from the
//     wall out to the shock layer), expands.
// Smooth in the state (C¹), so that Newton's difference quotients see a
// differentiable residual.
//
// Why: Roe's linearization carries its entropy and shear waves with no
// more dissipation than |Θ|, so across a strong shock the faces that lie
// along the flow let the shock's position decouple from one grid line to
// the next (the carbuncle and odd–even decoupling of Quirk, Int. J.
// Numer. Meth. Fluids 18, 1994). Measured on the 10° blunt cone at Mach 4
// (docs/viscous_flow.md): held at α 0, the pressure behind the bow shock
// beside the axis reached 3.6 times its mean around the axis in one
// meridian after 300 line iterations, and CN grew from 1e-9 to 2e-3;
// with NND's Steger–Warming splitting it stayed symmetric. Quirk's cure is
// the one taken, with Rusanov's flux for his HLLE (euler_flux.h says
// why): a flux without that mode in the cells a shock crosses, Roe's
// everywhere else, so a boundary layer keeps Roe's
// resolution (no wall-normal pressure gradient, and no compression).
//
// Each interior cell of `weight` (FlowBlock::Cell indexing, one double per
// stored cell) is written from the primitive variables `w` (ghosts
// filled) and the block's current faces; a periodic seam's ghosts take
// their partners' weights, an interface's come from the donor block
// (MultiBlockFlow), and every other ghost keeps what `weight` held (0
// where it was sized with 0).
class ShockSensor {
 public:
  static constexpr double kOnset = 0.05;
  static constexpr double kFull = 0.15;
  static constexpr double kCompression = 0.1;

  // REQUIRES: w holds kVars doubles per stored cell of `block`;
  // weight.size() == block.StoredCells().
  static void Evaluate(const FlowBlock& block, const std::vector<double>& w,
                       std::vector<double>& weight);
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_SHOCK_SENSOR_H_
