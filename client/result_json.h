#ifndef DYNDERIV_CLIENT_RESULT_JSON_H_
#define DYNDERIV_CLIENT_RESULT_JSON_H_

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "solver/ident/derivative.h"
#include "solver/loads/force_integrator.h"
#include "solver/theory/estimate.h"

namespace dynderiv::client {

// The JSON shapes shared by `run`, `identify` and `estimate` (and, in the
// proto mapping, by the service): coefficients by name; derivatives as
// {name, method, value, std_error, normalization} (static derivatives are
// per radian whatever the normalization says); estimates as
// {theory, name, value, normalization} plus the theory's notes.
nlohmann::json CoefficientsJson(const loads::Coefficients& c);
nlohmann::json DerivativesJson(
    const std::vector<ident::IdentifiedDerivative>& derivatives);
nlohmann::json EstimatesJson(const std::vector<theory::TheoryEstimate>& e,
                             ident::Normalization normalization);

// A human table of derivatives (identified or estimated).
void PrintDerivativeTable(
    const std::vector<ident::IdentifiedDerivative>& derivatives,
    bool with_errors, std::ostream& out);

}  // namespace dynderiv::client

#endif  // DYNDERIV_CLIENT_RESULT_JSON_H_
