#include "solver/flow/flux_scheme.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace dynderiv::flow {

absl::StatusOr<SchemeOptions> MakeSchemeOptions(const std::string& scheme,
                                                const std::string& limiter,
                                                double entropy_fix) {
  SchemeOptions o;
  if (scheme.empty() || scheme == "nnd") {
    o.flux = SchemeOptions::Flux::kStegerWarming;
    o.limiter = SchemeOptions::Limiter::kMinmod;
  } else if (scheme == "roe") {
    o.flux = SchemeOptions::Flux::kRoe;
    o.limiter = SchemeOptions::Limiter::kVanAlbada;
  } else {
    return absl::InvalidArgumentError(absl::StrFormat(
        "numerics.scheme = \"%s\" is not known; use \"nnd\" or \"roe\"",
        scheme));
  }
  if (limiter == "minmod") {
    o.limiter = SchemeOptions::Limiter::kMinmod;
  } else if (limiter == "van_albada") {
    o.limiter = SchemeOptions::Limiter::kVanAlbada;
  } else if (limiter == "none") {
    o.limiter = SchemeOptions::Limiter::kNone;
  } else if (!limiter.empty()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "numerics.limiter = \"%s\" is not known; use \"minmod\", "
        "\"van_albada\" or \"none\" (smooth flows only)",
        limiter));
  }
  if (entropy_fix != 0.0) {
    if (!std::isfinite(entropy_fix) || entropy_fix < 0.0 || entropy_fix > 0.5) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "numerics.entropy_fix = %g is outside [0, 0.5]", entropy_fix));
    }
    o.entropy_fix = entropy_fix;
  }
  return o;
}

}  // namespace dynderiv::flow
