#ifndef DYNDERIV_SOLVER_SPEC_FIELD_CHECKS_H_
#define DYNDERIV_SOLVER_SPEC_FIELD_CHECKS_H_

#include <cstdint>
#include <string>

#include "solver/status/field_violation.h"

namespace dynderiv::spec {

// A numeric range with open or closed ends, as the messages print it:
// "(0, 20]".
struct Range {
  double lo, hi;
  bool lo_open, hi_open;

  bool Contains(double v) const;
  std::string Text() const;
};
inline constexpr Range Closed(double lo, double hi) {
  return {lo, hi, false, false};
}
inline constexpr Range OpenClosed(double lo, double hi) {
  return {lo, hi, true, false};
}
inline constexpr Range Open(double lo, double hi) {
  return {lo, hi, true, true};
}

// Adds a violation "path = value: must be in <range>" (and " (default
// <table default>)" where the defaults table has one) when `value` is not
// finite or outside `range`. Returns whether it was in range.
bool CheckRange(FieldViolationList& violations, const std::string& path,
                double value, const Range& range);
bool CheckCount(FieldViolationList& violations, const std::string& path,
                uint64_t value, uint64_t lo, uint64_t hi);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_FIELD_CHECKS_H_
