#include "solver/ident/derivative.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

absl::string_view NormalizationName(Normalization n) {
  return n == Normalization::kLOver2V ? "L/2V" : "L/V";
}

absl::StatusOr<Normalization> ParseNormalization(absl::string_view text) {
  if (text == "L/V") return Normalization::kLOverV;
  if (text == "L/2V") return Normalization::kLOver2V;
  return absl::InvalidArgumentError(absl::StrCat(
      "normalization '", text, "' is not known; allowed: L/V, L/2V"));
}

IdentifiedDerivative ToNormalization(IdentifiedDerivative d,
                                     Normalization target) {
  if (d.is_rate && d.normalization != target) {
    // A rate per q·L/(2V) is twice the rate per q·L/V, so the derivative
    // doubles going to L/2V and halves coming back.
    const double factor = target == Normalization::kLOver2V ? 2.0 : 0.5;
    d.value *= factor;
    d.std_error *= factor;
  }
  d.normalization = target;
  return d;
}

std::vector<IdentifiedDerivative> ToNormalization(
    std::vector<IdentifiedDerivative> derivatives, Normalization target) {
  for (IdentifiedDerivative& d : derivatives) d = ToNormalization(d, target);
  return derivatives;
}

}  // namespace dynderiv::ident
