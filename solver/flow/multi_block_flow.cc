#include "solver/flow/multi_block_flow.h"

#include <algorithm>
#include <unordered_map>

#include "solver/grid/block_interface.h"

namespace dynderiv::flow {
namespace {

std::vector<std::unique_ptr<FlowBlock>> MakeBlocks(
    const grid::StructuredGrid& grid, const Eigen::Vector3d& pivot) {
  std::vector<std::unique_ptr<FlowBlock>> blocks;
  for (int b = 0; b < int(grid.blocks.size()); ++b) {
    blocks.push_back(std::make_unique<FlowBlock>(
        grid.blocks[b], grid::BlockPatches(grid, b), pivot));
  }
  return blocks;
}

std::vector<const FlowBlock*> Views(
    const std::vector<std::unique_ptr<FlowBlock>>& blocks) {
  std::vector<const FlowBlock*> views;
  for (const auto& b : blocks) views.push_back(b.get());
  return views;
}

}  // namespace

MultiBlockFlow::MultiBlockFlow(const grid::StructuredGrid& grid,
                               const Eigen::Vector3d& pivot,
                               const IdealGas& gas, const SchemeOptions& scheme,
                               const Primitive& freestream)
    : grid_(grid),
      blocks_(MakeBlocks(grid, pivot)),
      exchange_(grid, Views(blocks_)) {
  // Where each interface's first ghost layer sits: its donor cells,
  // moved back by a periodic connection's translation.
  std::vector<std::unordered_map<int64_t, Eigen::Vector3d>> centres(
      blocks_.size());
  for (const InterfaceExchange::GhostCopy& c : exchange_.copies()) {
    if (c.first_layer) centres[c.block][c.ghost] = c.centre;
  }
  for (size_t b = 0; b < blocks_.size(); ++b) {
    blocks_[b]->SetInterfaceGhostCentres(std::move(centres[b]));
    residuals_.push_back(std::make_unique<ResidualEvaluator>(
        *blocks_[b], gas, scheme, freestream));
  }
  parts_.resize(blocks_.size());
  part_r_.resize(blocks_.size());
}

void MultiBlockFlow::SetPose(const RigidPose& pose) {
  for (auto& b : blocks_) b->SetPose(pose);
}

int64_t MultiBlockFlow::CellCount() const {
  int64_t n = 0;
  for (const auto& b : blocks_) n += b->CellCount();
  return n;
}

size_t MultiBlockFlow::StateSize() const {
  size_t n = 0;
  for (const auto& r : residuals_) n += r->StateSize();
  return n;
}

size_t MultiBlockFlow::Offset(int b) const {
  size_t n = 0;
  for (int m = 0; m < b; ++m) n += residuals_[m]->StateSize();
  return n;
}

std::vector<double> MultiBlockFlow::UniformState(const Conservative& q) const {
  if (size() == 1) return residuals_[0]->UniformState(q);
  std::vector<double> u;
  u.reserve(StateSize());
  for (const auto& r : residuals_) {
    const std::vector<double> part = r->UniformState(q);
    u.insert(u.end(), part.begin(), part.end());
  }
  return u;
}

void MultiBlockFlow::Unpack(const std::vector<double>& u, int b,
                            std::vector<double>& part) const {
  const size_t begin = Offset(b), n = residuals_[b]->StateSize();
  part.assign(u.begin() + begin, u.begin() + begin + n);
}

void MultiBlockFlow::Pack(const std::vector<double>& part, int b,
                          std::vector<double>& u) const {
  std::copy(part.begin(), part.end(), u.begin() + Offset(b));
}

void MultiBlockFlow::Exchange(std::vector<std::vector<double>>& parts) const {
  if (exchange_.size() == 0) return;
  std::vector<std::vector<double>*> states;
  for (auto& p : parts) states.push_back(&p);
  exchange_.Exchange(states);
}

void MultiBlockFlow::ExchangeCellFields(
    std::vector<std::vector<double>>& parts) {
  const ResidualEvaluator& first = *residuals_[0];
  if (exchange_.size() == 0 ||
      (first.viscous() == nullptr && first.shock_fields().empty())) {
    return;
  }
  for (int b = 0; b < size(); ++b) residuals_[b]->UpdateGradients(parts[b]);
  for (const InterfaceExchange::GhostCopy& c : exchange_.copies()) {
    if (!c.first_layer) continue;
    ResidualEvaluator& to = *residuals_[c.block];
    const ResidualEvaluator& from = *residuals_[c.donor];
    if (to.viscous() != nullptr) {
      std::copy_n(from.viscous()->CellGradient(c.cell),
                  ViscousFluxes::kGradients,
                  to.viscous()->MutableCellGradient(c.ghost));
    }
    if (to.turbulence() != nullptr) {
      std::copy_n(from.turbulence()->CellGradient(c.cell),
                  SpalartAllmaras::kGradients,
                  to.turbulence()->MutableCellGradient(c.ghost));
    }
    if (!to.shock_fields().empty()) {
      to.SetGhostShockFields(c.ghost, from.ShockFields(c.cell));
    }
  }
}

void MultiBlockFlow::Evaluate(std::vector<double>& u, std::vector<double>& r) {
  r.resize(u.size());
  if (size() == 1 && exchange_.size() == 0) {
    residuals_[0]->Evaluate(u, r);
    return;
  }
  for (int b = 0; b < size(); ++b) Unpack(u, b, parts_[b]);
  Exchange(parts_);
  ExchangeCellFields(parts_);
  for (int b = 0; b < size(); ++b) {
    part_r_[b].resize(parts_[b].size());
    residuals_[b]->Evaluate(parts_[b], part_r_[b]);
    Pack(parts_[b], b, u);
    Pack(part_r_[b], b, r);
  }
}

}  // namespace dynderiv::flow
