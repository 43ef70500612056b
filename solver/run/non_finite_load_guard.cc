#include "solver/run/non_finite_load_guard.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "solver/run/history_channels.h"

namespace dynderiv::run {

absl::Status NonFiniteLoadGuard::CheckSample(const StepSample& sample) {
  for (const char* name : {channel::kCN, channel::kCA, channel::kCY,
                           channel::kCl, channel::kCm, channel::kCn}) {
    const auto it = sample.channels.find(name);
    if (it == sample.channels.end() || std::isfinite(it->second)) continue;
    return absl::FailedPreconditionError(absl::StrFormat(
        "physical step %d (t* = %g): non-finite loads (%s = %g); reduce "
        "numerics.cfl or the time step",
        sample.step, sample.t, name, it->second));
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::run
