#ifndef DYNDERIV_SOLVER_RUN_FLOW_SETUP_H_
#define DYNDERIV_SOLVER_RUN_FLOW_SETUP_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/flow/flux_scheme.h"
#include "solver/flow/ideal_gas.h"
#include "solver/grid/grid_from_spec.h"
#include "solver/loads/force_integrator.h"
#include "solver/time/pseudo_time.h"

namespace dynderiv::run {

// Everything the flow solver needs from a case, validated, defaults
// applied, lengths scaled by Lref.
struct FlowSetup {
  grid::CaseGrid grid;  // scaled by 1/Lref
  grid::StructuredGrid geometry_units_grid;
  double reference_length = 1.0;
  Eigen::Vector3d moment_centre = Eigen::Vector3d::Zero();  // scaled
  loads::ReferenceValues reference;
  flow::IdealGas gas;
  double mach = 0.0;
  double alpha = 0.0, beta = 0.0;  // radians
  flow::SchemeOptions scheme;
  time::PseudoTimeControls steady;
  int max_inner_iterations = 30;
  double inner_residual_drop = 3.0;
  int threads = 0;
};

// Validates the flow, reference and numerics parts of the spec and builds
// the grid. INVALID_ARGUMENT naming the field (numerics.cfl = -1 must be
// > 0, numerics.scheme = "x" is not known, flow.gamma = 1 is outside
// (1, 2], …). The flow solver runs single-block grids with the Euler model.
absl::StatusOr<FlowSetup> MakeFlowSetup(const v1::CaseSpec& spec,
                                        const grid::GridLimits& limits,
                                        const std::string& case_dir);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_FLOW_SETUP_H_
