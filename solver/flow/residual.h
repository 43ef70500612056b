#ifndef DYNDERIV_SOLVER_FLOW_RESIDUAL_H_
#define DYNDERIV_SOLVER_FLOW_RESIDUAL_H_

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "solver/flow/boundary_conditions.h"
#include "solver/flow/flow_block.h"
#include "solver/flow/flux_scheme.h"
#include "solver/flow/ideal_gas.h"
#include "solver/flow/looping_flight.h"
#include "solver/flow/shock_sensor.h"
#include "solver/flow/spalart_allmaras.h"
#include "solver/flow/viscous_flux.h"
#include "solver/flow/viscous_model.h"

namespace dynderiv::flow {

// The spatial discretization of one block: R(U) = Σ_faces F·A, the net
// outflow of mass, momentum and energy of every cell (cell-centred finite
// volume). Before the fluxes the boundary conditions fill the two ghost
// layers; after them the wall faces are made exactly impermeable (their
// flux is the pressure part only) and their pressures kept for the loads.
//
// Conservative variables are stored per cell, five consecutive doubles
// (ρ, ρu, ρv, ρw, ρE), at FlowBlock::Cell indices with ghosts; R uses the
// same indexing. Face fluxes are computed once per face into per-direction
// arrays and gathered per cell, so the threads never write the same cell
// and the result does not depend on their number.
class ResidualEvaluator {
 public:
  // REQUIRES: `block` outlives this; every patch kind is a known boundary.
  ResidualEvaluator(const FlowBlock& block, const IdealGas& gas,
                    const SchemeOptions& scheme, const Primitive& freestream);

  // Fills ghosts of `u` (so it is not const), then writes R into `r`
  // (interior cells). Also refreshes the face spectral radii.
  void Evaluate(std::vector<double>& u, std::vector<double>& r);

  // (|Θ| + a)·A of every face of direction d, from the last Evaluate.
  const std::vector<double>& SpectralRadius(int d) const { return lambda_[d]; }
  // Pressure on each wall face (patch order, then row order), from the last
  // Evaluate.
  struct WallFace {
    int d;
    int64_t face;
    // +1 when the stored face normal points out of the fluid (into the body).
    double outward;
    double pressure;
    // τ·n̂ of the viscous stress with the stored face normal, inertial
    // axes (zero for Euler): the fluid on the body exerts −outward·τ·n̂
    // per unit area.
    Eigen::Vector3d viscous_stress = Eigen::Vector3d::Zero();
    // q·n̂, the conductive heat flux along the stored face normal (zero for
    // Euler and on adiabatic walls).
    double heat_flux = 0.0;
    // y⁺ = ρ_w·u_τ·Δs/μ_w of the first cell height Δs (twice its centre's
    // distance from the face), u_τ = √(|τ_w|/ρ_w) from the stress's
    // tangential part: the meshing convention of SU2's and NASA's
    // turbulence-model guidance (zero for Euler).
    double y_plus = 0.0;
  };
  const std::vector<WallFace>& wall_faces() const { return wall_faces_; }

  // Solve in the body axes of a steady looping flight (the rotary
  // motion): Evaluate adds its source terms from then on.
  void SetLoopingFlight(const LoopingFlight& looping) { looping_ = looping; }

  // A forcing integrated over each cell, `source(block, r)` subtracting
  // five values per interior cell from r (FlowBlock::Cell indexing) at the
  // block's current pose: the manufactured solutions' source terms.
  using CellSource =
      std::function<void(const FlowBlock& block, std::vector<double>& r)>;
  void SetCellSource(CellSource source) { source_ = std::move(source); }

  // Navier–Stokes from then on: viscous fluxes and no-slip walls (isothermal
  // at model.WallTheta(), or adiabatic).
  void SetViscous(const ViscousModel& model);
  // Patch `patch`'s wall condition in place of the model's (its own wall
  // temperature, a surface velocity). REQUIRES: SetViscous first; the
  // patch a wall.
  void SetWallCondition(size_t patch, const WallCondition& wall);
  // Null for Euler.
  const ViscousFluxes* viscous() const { return viscous_.get(); }
  ViscousFluxes* viscous() { return viscous_.get(); }

  // RANS with Spalart–Allmaras from then on: the state gains ν̃, one double
  // per stored cell after the flow's five (StateSize), whose eddy viscosity
  // the viscous fluxes add; Evaluate fills its ghosts and leaves it
  // unchanged (a segregated solver relaxes it: segregated_turbulence.h).
  // `wall_distance`: per interior cell (WallDistance). REQUIRES:
  // SetViscous first.
  void SetTurbulence(std::vector<double> wall_distance);
  // Null for Euler and laminar flow.
  SpalartAllmaras* turbulence() { return turbulence_.get(); }
  const SpalartAllmaras* turbulence() const { return turbulence_.get(); }
  // The eddy viscosity μ_t/μ∞ of every face of direction d, from the last
  // Evaluate (empty without a turbulence model).
  const std::vector<double>& FaceEddyViscosity(int d) const { return eddy_[d]; }

  // Doubles in a state vector: 5 per stored cell, 6 with a turbulence
  // model.
  size_t StateSize() const;
  // The uniform state `q` (and ν̃∞ with a turbulence model).
  std::vector<double> UniformState(const Conservative& q) const;
  // Fills every ghost of `u` and refreshes primitive() without the fluxes:
  // what a segregated turbulence solver needs after the flow's update.
  void UpdateGhostsAndPrimitive(std::vector<double>& u);
  // UpdateGhostsAndPrimitive, then the viscous fluxes' and the turbulence
  // model's cell gradients (none for Euler) and the shock sensor's weights
  // (with carbuncle_fix): what a neighbour block's interface ghosts take
  // from this one (MultiBlockFlow::ExchangeCellFields).
  void UpdateGradients(std::vector<double>& u);
  // ShockSensor's fields of every stored cell, ShockSensor::kFields each
  // (empty unless the scheme blends Rusanov's in at shocks); an
  // interface's ghosts are set from the donor block's cells, which
  // Evaluate then leaves as they are.
  const std::vector<double>& shock_fields() const { return shock_fields_; }
  const double* ShockFields(int64_t cell) const {
    return shock_fields_.data() + ShockSensor::kFields * cell;
  }
  void SetGhostShockFields(int64_t ghost, const double* fields) {
    std::copy_n(fields, ShockSensor::kFields,
                shock_fields_.data() + ShockSensor::kFields * ghost);
  }
  // The blend of Rusanov's flux on the face with unit normal `n` between
  // stored cells `a` and `b` (ShockSensor::FaceWeight).
  // REQUIRES: !shock_fields().empty().
  double ShockFaceWeight(int64_t a, int64_t b, const Eigen::Vector3d& n) const {
    return ShockSensor::FaceWeight(ShockFields(a), ShockFields(b), n);
  }
  // Each patch's wall condition (slip for Euler).
  const std::vector<WallCondition>& wall_conditions() const { return walls_; }

  const IdealGas& gas() const { return gas_; }
  const SchemeOptions& scheme() const { return scheme_; }
  // The patches' kinds and rows, in block.patches() order.
  const std::vector<grid::BoundaryKind>& boundary_kinds() const {
    return kinds_;
  }
  const std::vector<std::vector<BoundaryRow>>& boundary_rows() const {
    return rows_;
  }
  const Primitive& freestream() const { return freestream_; }
  const FlowBlock& block() const { return block_; }
  // Primitive variables of every stored cell from the last Evaluate.
  const std::vector<double>& primitive() const { return w_; }

 private:
  void ApplyBoundaryConditions(std::vector<double>& u);
  void ComputeFaceFluxes(int d);

  const FlowBlock& block_;
  IdealGas gas_;
  SchemeOptions scheme_;
  Primitive freestream_;
  std::vector<double> w_;                      // primitive, stored cells
  std::vector<double> shock_fields_;           // kFields per stored cell
  std::array<std::vector<double>, 3> flux_;    // 5 per face, × area
  std::array<std::vector<double>, 3> lambda_;  // per face
  std::vector<WallFace> wall_faces_;
  std::vector<grid::BoundaryKind> kinds_;
  std::vector<std::vector<BoundaryRow>> rows_;
  std::optional<LoopingFlight> looping_;
  CellSource source_;
  // The viscous fluxes for the walls_ as they stand.
  void BuildViscousFluxes(const ViscousModel& model);

  std::vector<WallCondition> walls_;
  std::unique_ptr<ViscousFluxes> viscous_;
  std::unique_ptr<SpalartAllmaras> turbulence_;
  std::array<std::vector<double>, 3> eddy_;
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_RESIDUAL_H_
