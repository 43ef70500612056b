#include "solver/flow/interface_exchange.h"

#include <algorithm>

#include "solver/grid/block_interface.h"

namespace dynderiv::flow {
namespace {

// The ghost cells of one interface side, each with its donor cell.
void AddSide(const grid::StructuredGrid& grid,
             const std::vector<const FlowBlock*>& blocks,
             const grid::BlockInterface& c,
             std::vector<InterfaceExchange::GhostCopy>& copies) {
  const FlowBlock& block = *blocks[c.block];
  const FlowBlock& donor = *blocks[c.donor];
  const grid::StructuredBlock& nodes = grid.blocks[c.block];
  const grid::BlockFace face =
      *grid::FaceOfBox(nodes, grid::NodeBox{c.begin, c.end});
  const int d = static_cast<int>(face) / 2;
  const bool max_side = static_cast<int>(face) % 2 == 1;
  const int cells[3] = {block.ci(), block.cj(), block.ck()};
  const int donor_cells[3] = {donor.ci(), donor.cj(), donor.ck()};
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  for (int b = c.begin[t2]; b < c.end[t2]; ++b) {
    for (int a = c.begin[t1]; a < c.end[t1]; ++a) {
      for (int l = 0; l < 2; ++l) {
        grid::NodeIndex lo;
        lo[d] = max_side ? cells[d] + l : -1 - l;
        lo[t1] = a;
        lo[t2] = b;
        grid::NodeIndex hi = lo;
        for (int m = 0; m < 3; ++m) ++hi[m];
        const grid::NodeIndex p = grid::DonorNode(c, lo);
        const grid::NodeIndex q = grid::DonorNode(c, hi);
        int cell[3];
        for (int m = 0; m < 3; ++m) {
          // A donor one cell thick has a single layer for both ghosts.
          cell[m] = std::clamp(std::min(p[m], q[m]), 0, donor_cells[m] - 1);
        }
        copies.push_back(
            {c.block, block.Cell(lo[0], lo[1], lo[2]), c.donor,
             donor.Cell(cell[0], cell[1], cell[2]),
             donor.CentreReference(cell[0], cell[1], cell[2]) - c.translation,
             l == 0});
      }
    }
  }
}

}  // namespace

InterfaceExchange::InterfaceExchange(
    const grid::StructuredGrid& grid,
    const std::vector<const FlowBlock*>& blocks) {
  for (const FlowBlock* b : blocks) stored_.push_back(b->StoredCells());
  for (const grid::BlockInterface& c : grid.interfaces) {
    for (const grid::BlockInterface& side : {c, grid::Reversed(c)}) {
      AddSide(grid, blocks, side, copies_);
    }
  }
}

void InterfaceExchange::Exchange(
    const std::vector<std::vector<double>*>& states) const {
  const int64_t count = static_cast<int64_t>(copies_.size());
#pragma omp parallel for schedule(static) if (count > 4096)
  for (int64_t n = 0; n < count; ++n) {
    const GhostCopy& copy = copies_[n];
    std::vector<double>& to = *states[copy.block];
    const std::vector<double>& from = *states[copy.donor];
    for (int m = 0; m < kVars; ++m) {
      to[kVars * copy.ghost + m] = from[kVars * copy.cell + m];
    }
    const int64_t to_stored = stored_[copy.block];
    const int64_t from_stored = stored_[copy.donor];
    if (to.size() > size_t(kVars * to_stored) &&
        from.size() > size_t(kVars * from_stored)) {
      to[kVars * to_stored + copy.ghost] =
          from[kVars * from_stored + copy.cell];
    }
  }
}

}  // namespace dynderiv::flow
