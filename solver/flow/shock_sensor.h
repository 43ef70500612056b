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
// A face takes the weight only as far as it lies along the shock: with
// g = ∇p·h/p of each of its cells, t = 1 − (n̂·g)²/(|g|² + kGradientFloor²)
// (FaceWeight). The faces across the shock keep Roe's flux, and with it
// Roe's shock structure, and the faces along it, where the carbuncle's
// odd–even mode grows (Quirk's analysis; the H-correction of Sanders,
// Morano & Druguet, J. Comput. Phys. 145, 1998, damps those faces only
// too), take Rusanov's. With the weight on every face, Rusanov's
// dissipation across the bow shock changed the entropy layer the body sees
// as the shock slid through the sensor's ramps: the blunt cone's RANS
// Cm/α came out −0.44 at α 0.25°, −0.51 at 1° and −0.57 at 4° (NND, which
// has no such switch: −0.60, −0.58, −0.58), and its free vibration's
// Cm_α −0.50 to −0.54 by the three identifications (docs/viscous_flow.md).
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
// Each interior cell of `weight` (FlowBlock::Cell indexing, kFields
// doubles per stored cell: the weight, then g) is written from the
// primitive variables `w` (ghosts filled) and the block's current faces; a
// periodic seam's ghosts take their partners' fields, an interface's come
// from the donor block (MultiBlockFlow: g is a physical vector, so no
// index transform applies), and every other ghost keeps what `weight` held
// (0 where it was sized with 0: no blend on a boundary's faces beyond the
// inside cell's).
class ShockSensor {
 public:
  static constexpr int kFields = 4;
  static constexpr double kOnset = 0.05;
  static constexpr double kFull = 0.15;
  static constexpr double kCompression = 0.1;
  // Below it a cell's pressure gradient has no direction to speak of, and
  // all its faces take its weight: a captured shock has |g| of order 1
  // and more (the jump over one or two cells), a resolved flow O(h).
  static constexpr double kGradientFloor = 0.05;

  // REQUIRES: w holds kVars doubles per stored cell of `block`;
  // weight.size() == kFields * block.StoredCells().
  static void Evaluate(const FlowBlock& block, const std::vector<double>& w,
                       std::vector<double>& weight);

  // The blend of the face between the cells whose fields are `a` and `b`
  // (kFields each), its unit normal `n`: either cell's weight, smoothly,
  // 1 − (1 − t_a·w_a)(1 − t_b·w_b).
  static double FaceWeight(const double* a, const double* b,
                           const Eigen::Vector3d& n) {
    return 1.0 - (1.0 - Along(a, n) * a[0]) * (1.0 - Along(b, n) * b[0]);
  }

 private:
  static double Along(const double* cell, const Eigen::Vector3d& n) {
    const double across = n.x() * cell[1] + n.y() * cell[2] + n.z() * cell[3];
    const double g2 = cell[1] * cell[1] + cell[2] * cell[2] + cell[3] * cell[3];
    return 1.0 - across * across / (g2 + kGradientFloor * kGradientFloor);
  }
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_SHOCK_SENSOR_H_
