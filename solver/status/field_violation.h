#ifndef DYNDERIV_SOLVER_STATUS_FIELD_VIOLATION_H_
#define DYNDERIV_SOLVER_STATUS_FIELD_VIOLATION_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace dynderiv {

// One bad field of a request: where, what was given, what is allowed. The
// spec validators return these as data (a payload of an INVALID_ARGUMENT
// status), so the CLI, gRPC's BadRequest and the web API name every field
// without reading the message text back.
struct FieldViolation {
  std::string path;     // "flow.mach", "grid.boundaries[2].kind"
  std::string value;    // "-2", "\"x\"", "(absent)"
  std::string allowed;  // "in (0, 20]", "one of nnd, roe"
};

// INVALID_ARGUMENT for one field: message "path = value: allowed",
// carrying the violation as its payload.
absl::Status InvalidField(std::string path, std::string value,
                          std::string allowed);

// The violations a status carries (empty for OK, for other codes, and for
// INVALID_ARGUMENT errors that name no field).
std::vector<FieldViolation> FieldViolationsOf(const absl::Status& status);

// A lower layer's field error placed in the spec: every violation's path
// gets "prefix." in front; an INVALID_ARGUMENT without violations becomes
// one at `prefix` whose `allowed` is its message. Other codes pass as they
// are.
absl::Status PrefixFieldPaths(const absl::Status& status,
                              absl::string_view prefix);

// `status` with "prefix: " in front of its message, keeping its code and
// payloads (the violations), e.g. the case file's name.
absl::Status WithMessagePrefix(const absl::Status& status,
                               absl::string_view prefix);

// Collects the violations of several checks, so that a spec with three bad
// fields is refused naming all three.
class FieldViolationList {
 public:
  void Add(std::string path, std::string value, std::string allowed);
  // Takes the violations of `status`. An error that carries none (an
  // INVALID_ARGUMENT without a field, or any other code) is kept as it is
  // and returned by ToStatus when no violation was collected; the first
  // such error wins. Returns status.ok().
  bool Add(const absl::Status& status);

  bool empty() const { return violations_.empty() && other_.ok(); }
  const std::vector<FieldViolation>& violations() const { return violations_; }

  // OK when nothing was added; else INVALID_ARGUMENT listing every
  // violation (message and payload), or the other error when there are no
  // violations.
  absl::Status ToStatus() const;

 private:
  std::vector<FieldViolation> violations_;
  absl::Status other_;
};

// "%g" of a double, as the messages print numbers.
std::string FieldValue(double value);

}  // namespace dynderiv

#endif  // DYNDERIV_SOLVER_STATUS_FIELD_VIOLATION_H_
