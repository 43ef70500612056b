#include "server/derivative_proto.h"

#include <algorithm>

namespace dynderiv::server {
namespace {

void Add(const ident::IdentifiedDerivative& d, const DerivativeContext& context,
         v1::GetDerivativesResponse& response) {
  v1::Derivative* out = response.add_derivatives();
  // As the solver gives them (rates per q·L/V∞, which the store keeps);
  // GetDerivatives converts on request, where they are shown.
  out->set_name(d.name);
  out->set_method(d.method);
  out->set_value(d.value);
  out->set_std_error(d.std_error);
  out->set_is_rate(d.is_rate);
  out->set_normalization(d.normalization == ident::Normalization::kLOver2V
                             ? v1::L_OVER_2V
                             : v1::L_OVER_V);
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
      // A theory has no iterations to converge.
      v1::Provenance* p =
          response.mutable_derivatives()->rbegin()->mutable_provenance();
      p->clear_quality();
      p->clear_solves();
      p->clear_unconverged_solves();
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
