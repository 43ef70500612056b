#include "server/derivative_proto.h"

#include <algorithm>

namespace dynderiv::server {
namespace {

void Add(const ident::IdentifiedDerivative& d, const DerivativeContext& context,
         v1::GetDerivativesResponse& response) {
  v1::Derivative* out = response.add_derivatives();
  // Stored per q·L/V∞; GetDerivatives converts on request.
  const ident::IdentifiedDerivative stored =
      ident::ToNormalization(d, ident::Normalization::kLOverV);
  out->set_name(stored.name);
  out->set_method(stored.method);
  out->set_value(stored.value);
  out->set_std_error(stored.std_error);
  out->set_is_rate(stored.is_rate);
  out->set_normalization(v1::L_OVER_V);
  out->set_reference_length(context.reference_length);
  out->set_reference_area(context.reference_area);
  *out->mutable_moment_center() = context.moment_center;
  *out->mutable_provenance() = context.provenance;
  out->mutable_provenance()->set_cycles_used(response.cycles_used());
}

}  // namespace

v1::GetDerivativesResponse DerivativesResponse(
    const ident::IdentificationResult& identification,
    const std::vector<theory::TheoryEstimate>& estimates,
    const std::vector<std::string>& warnings,
    const DerivativeContext& context) {
  v1::GetDerivativesResponse response;
  response.set_frequency(identification.frequency);
  response.set_cycles_used(identification.cycles_used);
  for (const auto& d : identification.derivatives) Add(d, context, response);
  for (const auto& e : estimates) {
    for (auto d : e.derivatives) {
      d.method = e.theory;
      Add(d, context, response);
    }
  }
  // The runner repeats the identification's warnings among its own.
  for (const auto* list : {&warnings, &identification.warnings}) {
    for (const auto& w : *list) {
      if (std::find(response.warnings().begin(), response.warnings().end(),
                    w) == response.warnings().end()) {
        response.add_warnings(w);
      }
    }
  }
  return response;
}

}  // namespace dynderiv::server
