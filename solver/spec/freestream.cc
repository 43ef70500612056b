#include "solver/spec/freestream.h"

#include <numbers>

#include "solver/spec/field_checks.h"

namespace dynderiv::spec {

absl::StatusOr<FreestreamSpec> FreestreamFromSpec(const v1::FlowSpec& flow) {
  FieldViolationList violations;
  if (flow.mach() == 0.0) {
    violations.Add("flow.mach", "(absent)", "is required, in (0, 20]");
  } else {
    CheckRange(violations, "flow.mach", flow.mach(), OpenClosed(0, 20));
  }
  CheckRange(violations, "flow.gamma", flow.gamma(), OpenClosed(1, 2));
  CheckRange(violations, "flow.alpha_deg", flow.alpha_deg(), Closed(-30, 30));
  CheckRange(violations, "flow.beta_deg", flow.beta_deg(), Closed(-30, 30));
  if (!violations.empty()) return violations.ToStatus();
  FreestreamSpec f;
  f.mach = flow.mach();
  f.gamma = flow.gamma();
  f.alpha = flow.alpha_deg() * std::numbers::pi / 180.0;
  f.beta = flow.beta_deg() * std::numbers::pi / 180.0;
  return f;
}

}  // namespace dynderiv::spec
