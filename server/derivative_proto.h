#ifndef DYNDERIV_SERVER_DERIVATIVE_PROTO_H_
#define DYNDERIV_SERVER_DERIVATIVE_PROTO_H_

#include <string>
#include <vector>

#include "dynderiv/v1/service.pb.h"
#include "solver/ident/derivative.h"
#include "solver/theory/estimate.h"

namespace dynderiv::server {

// The reference frame and provenance every derivative of a case carries.
struct DerivativeContext {
  double reference_length = 1.0;
  double reference_area = 1.0;
  v1::Vector3 moment_center;
  v1::Provenance provenance;  // cycles_used is filled per response
};

// The identification's derivatives (and, when given, the engineering
// estimates, method = the theory's key) as the service reports them.
v1::GetDerivativesResponse DerivativesResponse(
    const ident::IdentificationResult& identification,
    const std::vector<theory::TheoryEstimate>& estimates,
    const std::vector<std::string>& warnings, const DerivativeContext& context);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_DERIVATIVE_PROTO_H_
