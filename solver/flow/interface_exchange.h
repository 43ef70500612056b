#ifndef DYNDERIV_SOLVER_FLOW_INTERFACE_EXCHANGE_H_
#define DYNDERIV_SOLVER_FLOW_INTERFACE_EXCHANGE_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solver/flow/flow_block.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::flow {

// The ghost cells of block interfaces: both ghost layers of each side of
// each 1-to-1 interface are the donor block's cells at depth 0 and 1
// across it, found by mapping each ghost cell's node box through the
// interface's transform (so any of CGNS's orientations, and a block's own
// seam, work alike). With two exact ghost layers the second-order inviscid
// stencil across an interface is the one inside a block, and a split grid
// gives the single-block residual to round-off.
//
// Corner and edge ghosts are not filled: no stencil of the residual reads
// them.
class InterfaceExchange {
 public:
  // REQUIRES: blocks[b] is the FlowBlock of grid.blocks[b], each built with
  // grid::BlockPatches; every interface passed grid::CheckInterface.
  InterfaceExchange(const grid::StructuredGrid& grid,
                    const std::vector<const FlowBlock*>& blocks);

  // Copies the donors' cells into every interface ghost of `states`:
  // states[b] is block b's state, kVars doubles per stored cell
  // (FlowBlock::Cell indexing), then, where its size says so, one more
  // (ν̃) per stored cell.
  void Exchange(const std::vector<std::vector<double>*>& states) const;

  // Ghost cells filled per Exchange.
  size_t size() const { return copies_.size(); }

  // One interface ghost and the donor cell whose state it takes.
  // `centre`: where the ghost sits in its block's reference axes, the donor
  // cell's centre moved back by a periodic connection's translation;
  // `first_layer`: it touches the block's interior (the layer the diffusive
  // fluxes read).
  struct GhostCopy {
    int block;
    int64_t ghost;
    int donor;
    int64_t cell;
    Eigen::Vector3d centre;
    bool first_layer;
  };
  const std::vector<GhostCopy>& copies() const { return copies_; }

 private:
  std::vector<GhostCopy> copies_;
  std::vector<int64_t> stored_;  // stored cells per block
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_INTERFACE_EXCHANGE_H_
