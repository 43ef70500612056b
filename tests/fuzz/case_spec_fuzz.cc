// The case spec as a client sends it: JSON through ParseCaseJson and
// ResolveCase, the daemon's submission path, with the grid built under a
// small cell limit (never from a file: the daemon refuses paths).
// Invariant: a resolved case printed as JSON, parsed and resolved again, is
// the same case (the same canonical fingerprint).
#include <google/protobuf/util/json_util.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "solver/spec/case_file.h"
#include "solver/spec/resolved_case.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

dynderiv::spec::ResolveOptions Options() {
  dynderiv::spec::ResolveOptions options;
  options.grid_limits.max_cells = 4000;
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dynderiv;
  if (size > 64 * 1024)
    return 0;  // the daemon's request limit is larger,
               // but no field needs this much
  const std::string json(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<v1::CaseSpec> spec = spec::ParseCaseJson(json, "fuzz");
  if (!spec.ok()) return 0;
  // Grids from files are the file readers' fuzzers' business.
  if (!spec->grid().plot3d_file().empty() ||
      !spec->grid().cgns_file().empty()) {
    return 0;
  }
  absl::StatusOr<spec::ResolvedCase> resolved =
      spec::ResolveCase(*spec, Options());
  if (!resolved.ok()) {
    FUZZ_CHECK(!resolved.status().message().empty(), "an error with no text");
    return 0;
  }
  std::string printed;
  google::protobuf::util::JsonPrintOptions print;
  print.preserve_proto_field_names = true;
  FUZZ_CHECK(google::protobuf::util::MessageToJsonString(resolved->spec,
                                                         &printed, print)
                 .ok(),
             "the resolved spec does not print as JSON");
  absl::StatusOr<v1::CaseSpec> again = spec::ParseCaseJson(printed, "again");
  FUZZ_CHECK(again.ok(), printed.c_str());
  absl::StatusOr<spec::ResolvedCase> twice =
      spec::ResolveCase(*again, Options());
  FUZZ_CHECK(twice.ok(), printed.c_str());
  FUZZ_CHECK(twice->fingerprint == resolved->fingerprint, printed.c_str());
  return 0;
}
