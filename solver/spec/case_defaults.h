#ifndef DYNDERIV_SOLVER_SPEC_CASE_DEFAULTS_H_
#define DYNDERIV_SOLVER_SPEC_CASE_DEFAULTS_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "dynderiv/v1/case.pb.h"

namespace dynderiv::spec {

// Which cases a default applies to.
enum class DefaultScope {
  kAlways,
  kGeneratedBody,     // a generated body-of-revolution grid
  kGeneratedSection,  // a generated section grid
  kViscousSection,    // a generated section grid, flow.model viscous
  kGeneratedPlate,    // a generated flat-plate grid
  kTargetYPlus,       // generated, viscous, grid.target_y_plus given
  kHalfBody,          // generated body, grid.half_body
  kFullBody,          // generated body, full revolution
  kNnd,               // numerics.scheme "nnd"
  kRoe,               // numerics.scheme "roe"
  kHarmonic,          // pitch, plunge, flap
  kDualTimeHarmonic,  // pitch, plunge, flap marched in time (dual_time)
  kHarmonicBalance,   // pitch, plunge, flap by harmonic_balance
  kFree,              // free vibration
  kViscous,           // flow.model LAMINAR or RANS_SA
  kLineImplicit,      // numerics.inner_solver "line_implicit" (not "lu_sgs")
  kLuSgs,             // numerics.inner_solver "lu_sgs"
  kNewtonKrylov,      // numerics.inner_solver "newton_krylov"
  kRansNewtonKrylov,  // newton_krylov with flow.model RANS_SA
  kFinnedBody,        // geometry.finned_body is set
};

// One row of the defaults table: the value a field takes when the spec
// leaves it out. Proto3 scalars without presence are "left out" at zero
// (or ""), optional ones when absent; an explicit value, 0 included, is
// never replaced.
struct FieldDefault {
  absl::string_view path;  // "numerics.cfl"
  DefaultScope scope;
  double number;           // numbers and enum values
  absl::string_view text;  // strings ("nnd"); empty for numbers
  // What the number means when it is not the value itself.
  absl::string_view rule;  // e.g. "× motion.free.duration"
};

// The table, in the order defaults are applied (scheme before limiter).
// This is the only place a case default is written; case.proto and the
// validators refer to it.
const std::vector<FieldDefault>& CaseDefaults();

// Fills every field the spec leaves out with its default (the rows whose
// scope holds, then the derived ones: identification.max_cycles is at
// least min_cycles, numerics.time_step is a fraction of the free
// motion's duration, numerics.checkpoint_interval one cycle for harmonic
// motions, a finned body's tip chord its root chord). Idempotent; never fails;
// bad values are left for the validators to report.
void ApplyDefaults(v1::CaseSpec* spec);

// One row's value as people read it: "5", "\"nnd\"", "0.001 × motion.free
// .duration".
std::string DefaultValueText(const FieldDefault& row);

// The number of `path`'s row that holds for every case (scope kAlways),
// for callers without a case spec (`dynderiv identify` on a history).
// REQUIRES: the table has such a row (a test walks the callers' paths).
double DefaultNumber(absl::string_view path);

// The default of `path` for messages and the docs, its rows joined by
// " or " ("64 or 128"); "" when the table has none.
std::string DefaultText(absl::string_view path);

}  // namespace dynderiv::spec

#endif  // DYNDERIV_SOLVER_SPEC_CASE_DEFAULTS_H_
