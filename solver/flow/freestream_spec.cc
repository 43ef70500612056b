#include "solver/flow/freestream_spec.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace dynderiv::flow {

absl::StatusOr<FreestreamSpec> FreestreamFromSpec(const v1::FlowSpec& flow) {
  constexpr double kMaxMach = 20.0, kMaxAngle = 30.0;
  if (!std::isfinite(flow.mach()) || flow.mach() <= 0.0 ||
      flow.mach() > kMaxMach) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "flow.mach = %g is outside (0, %g]%s", flow.mach(), kMaxMach,
        flow.mach() == 0.0 ? " (it is required)" : ""));
  }
  FreestreamSpec f;
  f.mach = flow.mach();
  f.gamma = flow.has_gamma() ? flow.gamma() : 1.4;
  if (!std::isfinite(f.gamma) || f.gamma <= 1.0 || f.gamma > 2.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("flow.gamma = %g is outside (1, 2]", flow.gamma()));
  }
  for (auto [name, value] : {std::pair{"flow.alpha_deg", flow.alpha_deg()},
                             std::pair{"flow.beta_deg", flow.beta_deg()}}) {
    if (!std::isfinite(value) || std::abs(value) > kMaxAngle) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s = %g is outside [-%g, %g]", name, value, kMaxAngle, kMaxAngle));
    }
  }
  f.alpha = flow.alpha_deg() * std::numbers::pi / 180.0;
  f.beta = flow.beta_deg() * std::numbers::pi / 180.0;
  return f;
}

}  // namespace dynderiv::flow
