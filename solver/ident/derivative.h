#ifndef DYNDERIV_SOLVER_IDENT_DERIVATIVE_H_
#define DYNDERIV_SOLVER_IDENT_DERIVATIVE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace dynderiv::ident {

// How rate derivatives are made nondimensional. Static derivatives (per
// radian) are the same in both.
enum class Normalization {
  kLOverV,   // per q·L/V∞ (dynderiv's storage convention)
  kLOver2V,  // per q·L/(2V∞), the aircraft convention: values × 2
};

absl::string_view NormalizationName(Normalization n);  // "L/V", "L/2V"
absl::StatusOr<Normalization> ParseNormalization(absl::string_view text);

// One identified stability derivative.
struct IdentifiedDerivative {
  std::string name;    // "Cm_alpha", "Cm_q_plus_alphadot", "CN_alphadot", ...
  std::string method;  // identification method key
  double value = 0.0;
  double std_error = 0.0;
  Normalization normalization = Normalization::kLOverV;
  bool is_rate = false;  // true for q, α̇ and q + α̇ derivatives
};

// Converts rate derivatives to `target`. The solver and the store speak
// per L/V only; this runs once, where values are shown (the CLI, the
// store's reads for GetDerivatives and the web API).
IdentifiedDerivative ToNormalization(IdentifiedDerivative d,
                                     Normalization target);
std::vector<IdentifiedDerivative> ToNormalization(
    std::vector<IdentifiedDerivative> derivatives, Normalization target);

// Everything an identification reports besides the derivatives.
struct IdentificationResult {
  std::vector<IdentifiedDerivative> derivatives;
  // Forcing frequency (forced) or damped frequency ν (free; 0 when the
  // response does not oscillate), radians per unit t*.
  double frequency = 0.0;
  // Whole periodic cycles used (forced) or oscillation cycles in the record
  // (free).
  int cycles_used = 0;
  double window_start = 0.0;  // t* range analysed
  double window_end = 0.0;
  // Forced: max over responses of √(|C2|² + |C3|²) / |C1| (harmonics).
  double harmonic_ratio = 0.0;
  // Forced: max over derivatives of the relative cycle-to-cycle standard
  // deviation (0 with one cycle).
  double cycle_spread = 0.0;
  // Forced: amplitude and mean of the motion used, degrees.
  double amplitude_deg = 0.0;
  double mean_deg = 0.0;
  // Free: "oscillatory", "overdamped" or "critical".
  std::string regime;
  std::vector<std::string> warnings;
};

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_DERIVATIVE_H_
