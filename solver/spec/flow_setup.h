#ifndef DYNDERIV_SOLVER_SPEC_FLOW_SETUP_H_
#define DYNDERIV_SOLVER_SPEC_FLOW_SETUP_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/flow/flux_scheme.h"
#include "solver/flow/ideal_gas.h"
#include "solver/flow/viscous_model.h"
#include "solver/loads/force_integrator.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/time/pseudo_time.h"
#include "solver/time/solver_registry.h"

namespace dynderiv::spec {

// Everything the flow solver needs from a case, validated, lengths scaled
// by Lref. The values come from the spec (defaults applied) only.
struct FlowSetup {
  CaseGrid grid;  // scaled by 1/Lref
  grid::StructuredGrid geometry_units_grid;
  double reference_length = 1.0;  // Lref, geometry units
  double reference_area = 1.0;    // Sref, geometry units
  Eigen::Vector3d moment_centre = Eigen::Vector3d::Zero();  // scaled
  loads::ReferenceValues reference;
  flow::IdealGas gas;
  double mach = 0.0;
  double alpha = 0.0, beta = 0.0;  // radians
  flow::SchemeOptions scheme;
  // flow.model LAMINAR or RANS_SA: the Navier–Stokes equations (none:
  // Euler).
  std::optional<flow::ViscousModel> viscous;
  // flow.model RANS_SA: with the Spalart–Allmaras model (SA-neg).
  bool turbulent = false;
  time::PseudoTimeControls steady;
  int max_inner_iterations = 0;
  double inner_residual_drop = 0.0;
  // The Cauchy test on the loads (0: off), a fraction of their amplitude.
  double inner_load_tolerance = 0.0;
  bool extrapolate_start = true;
  time::InnerSolverOptions inner_solver;
  int threads = 0;
};

// REQUIRES: defaults applied (ApplyDefaults).
// Validates the flow, reference and numerics parts of the spec:
// INVALID_ARGUMENT with a violation for every bad field (numerics.cfl = -1
// must be > 0, numerics.scheme = "x" is not known, flow.gamma = 1 is
// outside (1, 2], …). The grid is left empty: BuildFlowGrid adds it.
absl::StatusOr<FlowSetup> MakeFlowSetup(const v1::CaseSpec& spec);

// Builds the case's grid into `setup` (scaled by Lref; the flow solver runs
// single-block grids with the Euler model). The expensive part of
// resolving a case.
absl::Status BuildFlowGrid(const v1::CaseSpec& spec, const GridLimits& limits,
                           const GridFiles& files, FlowSetup& setup);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_FLOW_SETUP_H_
