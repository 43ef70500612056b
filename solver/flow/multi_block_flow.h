#ifndef DYNDERIV_SOLVER_FLOW_MULTI_BLOCK_FLOW_H_
#define DYNDERIV_SOLVER_FLOW_MULTI_BLOCK_FLOW_H_

#include <memory>
#include <vector>

#include "solver/flow/flow_block.h"
#include "solver/flow/interface_exchange.h"
#include "solver/flow/residual.h"
#include "solver/grid/structured_block.h"

namespace dynderiv::flow {

// The flow of a multi-block grid: one FlowBlock and ResidualEvaluator per
// block, the interface exchange between them, and the state of the whole
// grid as one vector, each block's state (ResidualEvaluator::StateSize,
// FlowBlock::Cell indexing) after the one before. Checkpoints, dual time
// and the loads see that one vector; the blocks' solvers see their parts.
//
// A grid of one block is that block's state unchanged: a single-block run
// takes the same operations, bit for bit, as before blocks existed.
class MultiBlockFlow {
 public:
  // REQUIRES: every interface of `grid` passed grid::CheckInterface;
  // `grid` outlives this.
  MultiBlockFlow(const grid::StructuredGrid& grid, const Eigen::Vector3d& pivot,
                 const IdealGas& gas, const SchemeOptions& scheme,
                 const Primitive& freestream);

  int size() const { return int(blocks_.size()); }
  FlowBlock& block(int b) { return *blocks_[b]; }
  const FlowBlock& block(int b) const { return *blocks_[b]; }
  ResidualEvaluator& residual(int b) { return *residuals_[b]; }
  const ResidualEvaluator& residual(int b) const { return *residuals_[b]; }
  const grid::StructuredGrid& grid() const { return grid_; }
  const InterfaceExchange& exchange() const { return exchange_; }

  // Every block moves with the body.
  void SetPose(const RigidPose& pose);
  const RigidPose& pose() const { return blocks_[0]->pose(); }

  int64_t CellCount() const;
  // Doubles in the whole state, and where block b's part begins. The
  // sizes follow the evaluators' (a turbulence model adds ν̃): ask after
  // the flow model is set.
  size_t StateSize() const;
  size_t Offset(int b) const;
  // The uniform state `q` (and ν̃∞ with a turbulence model) everywhere.
  std::vector<double> UniformState(const Conservative& q) const;

  // Block b's part of `u`, and back.
  void Unpack(const std::vector<double>& u, int b,
              std::vector<double>& part) const;
  void Pack(const std::vector<double>& part, int b,
            std::vector<double>& u) const;

  // Fills every ghost of `u` (interfaces from the donors, then each
  // block's boundary conditions; the interface gradients of a viscous flow)
  // and writes R of every block into `r`
  // (FlowBlock::Cell indexing at each block's offset).
  void Evaluate(std::vector<double>& u, std::vector<double>& r);

  // Copies the donors' cells into the interface ghosts of the blocks'
  // own states (parts[b] block b's).
  void Exchange(std::vector<std::vector<double>>& parts) const;
  // After Exchange, for viscous flows and for Roe with the carbuncle fix:
  // every block's cell gradients and shock-sensor weights from its part
  // (its boundary ghosts filled on the way), then the donors' into the
  // first layer of interface ghosts, which each block's evaluations then
  // keep (ViscousFluxes, SpalartAllmaras, ResidualEvaluator). With the
  // ghosts' centres (FlowBlock::DonorGhostCentre) the diffusive fluxes
  // across an interface are those inside one block, and with the weights
  // the blend of an interface's faces is the one inside a block (each side
  // computes their flux). Nothing for Euler with NND.
  void ExchangeCellFields(std::vector<std::vector<double>>& parts);

 private:
  const grid::StructuredGrid& grid_;
  std::vector<std::unique_ptr<FlowBlock>> blocks_;
  std::vector<std::unique_ptr<ResidualEvaluator>> residuals_;
  InterfaceExchange exchange_;
  // Scratch for Evaluate.
  std::vector<std::vector<double>> parts_, part_r_;
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_MULTI_BLOCK_FLOW_H_
