#ifndef DYNDERIV_SOLVER_SPEC_FREESTREAM_H_
#define DYNDERIV_SOLVER_SPEC_FREESTREAM_H_

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"

namespace dynderiv::spec {

// The freestream of a case, validated once for every user of the spec (the
// grid generator sizes its outer boundary with it, the solver runs with it).
struct FreestreamSpec {
  double mach = 0.0;
  double gamma = 0.0;
  double alpha = 0.0;  // radians
  double beta = 0.0;   // radians
};

// REQUIRES: defaults applied (ApplyDefaults).
// INVALID_ARGUMENT with a violation for each bad field: flow.mach outside
// (0, 20] (0 means it is missing), flow.gamma outside (1, 2],
// flow.alpha_deg or flow.beta_deg outside [-30, 30].
absl::StatusOr<FreestreamSpec> FreestreamFromSpec(const v1::FlowSpec& flow);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_FREESTREAM_H_
