#include "client/result_json.h"

#include "absl/strings/str_format.h"

namespace dynderiv::client {

nlohmann::json CoefficientsJson(const loads::Coefficients& c) {
  return {{"CN", c.CN}, {"CA", c.CA}, {"CY", c.CY}, {"Cl", c.Cl},
          {"Cm", c.Cm}, {"Cn", c.Cn}, {"CL", c.CL}, {"CD", c.CD}};
}

nlohmann::json DerivativesJson(
    const std::vector<ident::IdentifiedDerivative>& derivatives) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : derivatives) {
    out.push_back(
        {{"name", d.name},
         {"method", d.method},
         {"value", d.value},
         {"std_error", d.std_error},
         {"normalization", ident::NormalizationName(d.normalization)}});
  }
  return out;
}

nlohmann::json EstimatesJson(const std::vector<theory::TheoryEstimate>& e,
                             ident::Normalization normalization) {
  nlohmann::json out = nlohmann::json::array();
  for (const theory::TheoryEstimate& t : e) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& d : t.derivatives) {
      const ident::IdentifiedDerivative n =
          ident::ToNormalization(d, normalization);
      values.push_back(
          {{"name", n.name},
           {"value", n.value},
           {"normalization", ident::NormalizationName(n.normalization)}});
    }
    out.push_back(
        {{"theory", t.theory}, {"derivatives", values}, {"notes", t.notes}});
  }
  return out;
}

void PrintDerivativeTable(
    const std::vector<ident::IdentifiedDerivative>& derivatives,
    bool with_errors, std::ostream& out) {
  out << absl::StrFormat("%-22s %-18s %14s %12s  %s\n", "derivative", "method",
                         "value", with_errors ? "std_error" : "", "per");
  for (const auto& d : derivatives) {
    out << absl::StrFormat(
        "%-22s %-18s %14.6f %12s  %s\n", d.name, d.method, d.value,
        with_errors ? absl::StrFormat("%.3e", d.std_error) : "",
        d.is_rate ? ident::NormalizationName(d.normalization) : "rad");
  }
}

}  // namespace dynderiv::client
