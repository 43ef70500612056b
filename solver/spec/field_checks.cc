#include "solver/spec/field_checks.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/spec/case_defaults.h"

namespace dynderiv::spec {
namespace {

std::string WithDefault(const std::string& path, std::string allowed) {
  const std::string d = DefaultText(path);
  if (d.empty()) return allowed;
  return absl::StrCat(allowed, " (leave it out for the default ", d, ")");
}

}  // namespace

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string Range::Text() const {
  return absl::StrFormat("%s%g, %g%s", lo_open ? "(" : "[", lo, hi,
                         hi_open ? ")" : "]");
}

bool CheckRange(FieldViolationList& violations, const std::string& path,
                double value, const Range& range) {
  if (range.Contains(value)) return true;
  violations.Add(path, FieldValue(value),
                 WithDefault(path, absl::StrCat("must be in ", range.Text())));
  return false;
}

bool CheckCount(FieldViolationList& violations, const std::string& path,
                uint64_t value, uint64_t lo, uint64_t hi) {
  if (value >= lo && value <= hi) return true;
  violations.Add(
      path, absl::StrCat(value),
      WithDefault(path, absl::StrCat("must be in [", lo, ", ", hi, "]")));
  return false;
}

}  // namespace dynderiv::spec
