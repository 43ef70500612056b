#ifndef DYNDERIV_SERVER_CASE_INDEX_H_
#define DYNDERIV_SERVER_CASE_INDEX_H_

#include <cstdint>
#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "dynderiv/v1/service.pb.h"
#include "solver/spec/run_plan.h"

namespace dynderiv::server {

// The columns the derivative database is searched by, taken from a
// validated spec (QueryDerivativesRequest documents each).
struct CaseIndex {
  v1::GeometryFamily family = v1::GEOMETRY_FAMILY_UNSPECIFIED;
  std::string motion;  // spec::MotionKindName
  double mach = 0.0;
  // Mean incidence: flow.alpha_deg plus the motion's mean_deg.
  double alpha_deg = 0.0;
  double reduced_frequency = 0.0;  // harmonic motions, else 0
  // Harmonic amplitude, or a free motion's initial deflection.
  double amplitude_deg = 0.0;
  // Moment-centre x from the nose as a fraction of the body length (of
  // the chord for sections).
  double cg_x_fraction = 0.0;
  int64_t grid_cells = 0;
  // flow.model, MODEL_UNSPECIFIED stored as the EULER it means.
  v1::FlowSpec::Model flow_model = v1::FlowSpec::EULER;
  // numerics.time_method (DUAL_TIME for every motion but a harmonic
  // balance).
  v1::TimeMethod time_method = v1::DUAL_TIME;
  // flow.sa_compressibility_correction (only RANS_SA may set it).
  bool sa_compressibility_correction = false;
  // Every numeric field of the geometry, by spec path
  // ("ogive_cylinder.total_length_calibers").
  std::map<std::string, double> geometry_parameters;
};

// The flow model a case is stored and searched by: EULER for
// MODEL_UNSPECIFIED, which means it.
inline v1::FlowSpec::Model StoredFlowModel(v1::FlowSpec::Model model) {
  return model == v1::FlowSpec::MODEL_UNSPECIFIED ? v1::FlowSpec::EULER : model;
}

// The time method a case is stored and searched by.
inline v1::TimeMethod StoredTimeMethod(const v1::CaseSpec& spec) {
  return spec.numerics().time_method() == "harmonic_balance"
             ? v1::HARMONIC_BALANCE
             : v1::DUAL_TIME;
}

// REQUIRES: `spec` passed MakeRunPlan and MakeFlowSetup (`plan` is its
// plan, `grid_cells` its grid's size).
absl::StatusOr<CaseIndex> IndexCase(const v1::CaseSpec& spec,
                                    const spec::RunPlan& plan,
                                    int64_t grid_cells);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_INDEX_H_
