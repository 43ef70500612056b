#ifndef DYNDERIV_SOLVER_FLOW_IMPLICIT_OPERATOR_H_
#define DYNDERIV_SOLVER_FLOW_IMPLICIT_OPERATOR_H_

#include <array>
#include <vector>

#include "solver/flow/flux_jacobian.h"
#include "solver/flow/residual.h"

namespace dynderiv::flow {

// ∂R/∂U of the first-order residual, face by face (held in single
// precision: StoredJacobian): for every face of every
// direction the 5×5 blocks ∂(F·n̂·A)/∂U of its flux with respect to the
// state on its low-index side (`Left`) and its high-index side (`Right`).
// The blocks of the cells' rows follow: a cell gains Left of its high face
// and −Right of its low face on its diagonal, Right of its high face and
// −Left of its low face towards those neighbours.
//
// Interior faces: for Steger–Warming the exact derivatives ∂F⁺/∂U_L and
// ∂F⁻/∂U_R of the split fluxes (not the frozen-eigenvalue A± = R·Λ±·R⁻¹ of
// DPLR: where the flow is tangent to a face, Θ ≈ 0, those miss an O(|u|)
// term, and measured on a sharp cone at Mach 2.5 the iterations diverged
// with them at CFL 10 while they converge with the exact ones); for Roe
// ½(A(U_L) + |Â|), ½(A(U_R) − |Â|) with |Â| at Roe's average, exact at
// equal states without entropy fix, as SU2's upwind Jacobians. Boundary faces
// are linearized, not lagged: the derivative of their whole first-order flux —
// the ghost state the condition makes from the cell inside, the scheme's flux,
// and the wall's impermeability — with respect to that cell, by central
// differences (CentralDifferenceJacobian: far more accurate than relaxation
// needs). The blocks of a boundary face sit on the inside cell's side; the
// other side is zero, except on periodic faces, whose outside block couples the
// cell at the other end of the block (the same cell the ghost copies).
// The source of a looping flight is left out (its rate is of order 0.001).
class ImplicitOperator {
 public:
  // REQUIRES: `residual` outlives this.
  explicit ImplicitOperator(const ResidualEvaluator& residual);

  // Linearizes about `u`, whose ghosts the last Evaluate of the residual
  // filled (the primitive state of that Evaluate is used).
  void Linearize(const std::vector<double>& u);

  // The blocks in double, from their single-precision store.
  FluxJacobian Left(int d, int64_t face) const {
    return left_[d][face].cast<double>();
  }
  FluxJacobian Right(int d, int64_t face) const {
    return right_[d][face].cast<double>();
  }
  // The blocks as stored, for products by Times (flux_jacobian.h).
  const StoredJacobian& StoredLeft(int d, int64_t face) const {
    return left_[d][face];
  }
  const StoredJacobian& StoredRight(int d, int64_t face) const {
    return right_[d][face];
  }
  // True when both ends of direction d are periodic: the neighbour of the
  // last cell is the first.
  bool Periodic(int d) const { return periodic_[d]; }

  // out = (∂R/∂U)·v over the interior cells (FlowBlock::Cell indexing; the
  // ghosts of v are not read).
  void Apply(const std::vector<double>& v, std::vector<double>& out) const;

  // Bytes held by the blocks.
  size_t MemoryBytes() const;

 private:
  void LinearizeInteriorFaces(int d);
  void LinearizeBoundaryFaces(const std::vector<double>& u);

  const ResidualEvaluator& residual_;
  const FlowBlock& block_;
  std::array<std::vector<StoredJacobian>, 3> left_, right_;
  std::array<bool, 3> periodic_{false, false, false};
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_IMPLICIT_OPERATOR_H_
