#include "solver/theory/estimate.h"

namespace dynderiv::theory {

void AddDerivative(TheoryEstimate& estimate, const std::string& name,
                   double value, bool is_rate) {
  ident::IdentifiedDerivative d;
  d.name = name;
  d.method = estimate.theory;
  d.value = value;
  d.is_rate = is_rate;
  estimate.derivatives.push_back(d);
}

}  // namespace dynderiv::theory
