#ifndef DYNDERIV_SOLVER_THEORY_ESTIMATE_H_
#define DYNDERIV_SOLVER_THEORY_ESTIMATE_H_

#include <string>
#include <vector>

#include "solver/ident/derivative.h"

namespace dynderiv::theory {

// Where a theory's numbers are taken: Lref, Sref and the moment centre in
// geometry units (body axes, x from the nose).
struct ReferenceFrame {
  double length = 1.0;
  double area = 1.0;
  double moment_x = 0.0;
};

// One theory's derivatives: `method` of each is the theory key
// ("slender_body", "newtonian", "linear_supersonic", "piston"), rate
// derivatives per q·Lref/V∞, std_error 0 (a theory has none).
struct TheoryEstimate {
  std::string theory;
  std::vector<ident::IdentifiedDerivative> derivatives;
  std::vector<std::string> notes;
};

// Adds a derivative of `theory` to `estimate`.
void AddDerivative(TheoryEstimate& estimate, const std::string& name,
                   double value, bool is_rate);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_ESTIMATE_H_
