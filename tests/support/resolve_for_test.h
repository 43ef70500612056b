#ifndef DYNDERIV_TESTS_SUPPORT_RESOLVE_FOR_TEST_H_
#define DYNDERIV_TESTS_SUPPORT_RESOLVE_FOR_TEST_H_

#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "solver/run/case_run.h"
#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::test {

// The parts of spec::ResolveCase a test uses, each by the one resolution
// every entry point runs (defaults applied, grid built from `case_dir`).
inline absl::StatusOr<spec::FlowSetup> ResolvedFlow(
    const v1::CaseSpec& spec, const std::string& case_dir = "") {
  spec::ResolveOptions options;
  options.files.case_dir = case_dir;
  auto r = spec::ResolveCase(spec, options);
  if (!r.ok()) return r.status();
  return std::move(r->flow);
}

inline absl::StatusOr<spec::RunPlan> ResolvedPlan(const v1::CaseSpec& spec) {
  spec::ResolveOptions options;
  options.build_grid = false;
  auto r = spec::ResolveCase(spec, options);
  if (!r.ok()) return r.status();
  return std::move(r->plan);
}

// The checkpoint fingerprint (0 when the spec does not resolve).
inline uint64_t ResolvedFingerprint(const v1::CaseSpec& spec) {
  spec::ResolveOptions options;
  options.build_grid = false;
  auto r = spec::ResolveCase(spec, options);
  return r.ok() ? r->fingerprint : 0;
}

// Parses a case in the JSON mapping, resolves it and runs it without
// observers: what `dynderiv run` does, for tests of whole cases.
inline absl::StatusOr<run::CaseResult> RunCase(const v1::CaseSpec& spec) {
  auto r = spec::ResolveCase(spec, spec::ResolveOptions());
  if (!r.ok()) return r.status();
  return run::RunCase(r->flow, r->plan, run::RunControls());
}
inline absl::StatusOr<run::CaseResult> RunCaseJson(const std::string& json) {
  auto spec = spec::ParseCaseJson(json, "test case");
  if (!spec.ok()) return spec.status();
  return RunCase(*spec);
}

}  // namespace dynderiv::test

#endif  // DYNDERIV_TESTS_SUPPORT_RESOLVE_FOR_TEST_H_
