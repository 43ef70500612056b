#ifndef DYNDERIV_SOLVER_RUN_FLOW_FIELDS_H_
#define DYNDERIV_SOLVER_RUN_FLOW_FIELDS_H_

#include <vector>

#include "solver/flow/flow_block.h"
#include "solver/flow/multi_block_flow.h"
#include "solver/flow/residual.h"
#include "solver/grid/structured_block.h"
#include "solver/grid/vtk_writer.h"

namespace dynderiv::run {

// Cell fields for output, in the block's i-fastest cell order: density,
// velocity (3 per cell, inertial axes), pressure, Mach number and Cp, all
// nondimensional (ρ∞, V∞); with a turbulence model also ν̃/ν∞ and the
// eddy viscosity ratio μ_t/μ (empty otherwise).
struct FlowFields {
  std::vector<double> density, velocity, pressure, mach, cp;
  std::vector<double> nu_tilde, eddy_viscosity_ratio;
};

// The fields of the state of the last residual evaluation; `u` that state
// (read for a turbulence model's ν̃).
FlowFields CellFields(const flow::FlowBlock& block,
                      const flow::ResidualEvaluator& residual,
                      const std::vector<double>& u);

// Every block's fields, from the whole state `u` of the last
// MultiBlockFlow::Evaluate.
std::vector<FlowFields> CellFields(const flow::MultiBlockFlow& flow,
                                   const std::vector<double>& u);

// The fields as VTK cell arrays, named as ParaView shows them.
std::vector<grid::CellField> VtkCellFields(const FlowFields& fields);
std::vector<std::vector<grid::CellField>> VtkCellFields(
    const std::vector<FlowFields>& fields);

// `reference` (geometry units) moved to `pose`, whose translation is in
// reference lengths of `length`: the grid where the body is now.
grid::StructuredBlock MovedBlock(const grid::StructuredBlock& reference,
                                 const flow::RigidPose& pose,
                                 const Eigen::Vector3d& pivot_reference,
                                 double length);
std::vector<grid::StructuredBlock> MovedBlocks(
    const std::vector<grid::StructuredBlock>& reference,
    const flow::RigidPose& pose, const Eigen::Vector3d& pivot_reference,
    double length);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_FLOW_FIELDS_H_
