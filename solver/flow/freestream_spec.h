#ifndef DYNDERIV_SOLVER_FLOW_FREESTREAM_SPEC_H_
#define DYNDERIV_SOLVER_FLOW_FREESTREAM_SPEC_H_

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"

namespace dynderiv::flow {

// The freestream of a case, validated once for every user of the spec (the
// grid generator sizes its outer boundary with it, the solver runs with it).
struct FreestreamSpec {
  double mach = 0.0;
  double gamma = 1.4;
  double alpha = 0.0;  // radians
  double beta = 0.0;   // radians
};

// INVALID_ARGUMENT naming the field: flow.mach outside (0, 20] (0 means it
// is missing), flow.gamma given outside (1, 2] (absent: 1.4),
// flow.alpha_deg or flow.beta_deg outside [-30, 30].
absl::StatusOr<FreestreamSpec> FreestreamFromSpec(const v1::FlowSpec& flow);

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_FREESTREAM_SPEC_H_
