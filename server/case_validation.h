#ifndef DYNDERIV_SERVER_CASE_VALIDATION_H_
#define DYNDERIV_SERVER_CASE_VALIDATION_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "dynderiv/v1/case.pb.h"
#include "server/case_index.h"
#include "solver/spec/resolved_case.h"

namespace dynderiv::server {

// What one case may ask of the daemon.
struct CaseLimits {
  int64_t max_cells = 2'000'000;
  int max_steps = 20'000;
  int max_tags = 32;
  // Largest grid file UploadGrid takes.
  int64_t max_grid_bytes = 256 << 20;
  // Where the uploaded grids are (the daemon's data_dir/grids); "": none.
  std::string uploaded_grid_dir;
};

struct ValidatedCase {
  spec::ResolvedCase resolved;
  CaseIndex index;
};

// The whole case checked before it is queued, as the runner will see it:
// the name and tags, then spec::ResolveCase (motion, numerics,
// identification, geometry, and the generated grid). INVALID_ARGUMENT with
// a violation for every bad field (status/field_violation.h);
// RESOURCE_EXHAUSTED for a grid or a run past `limits`. Grids from files
// (grid.plot3d_file, grid.cgns_file) are refused: a remote client must not
// name files on the daemon's machine; it uploads them (grid_store.h) and
// names them by grid.uploaded_grid, whose owner the service checks.
absl::StatusOr<ValidatedCase> ValidateCase(const v1::CaseSpec& spec,
                                           const CaseLimits& limits);

// ValidateCase in its two parts. CheckCase is cheap (no grid: fit for an
// RPC thread, before the idempotency lookup); PrepareCase builds the grid
// (errors naming grid and geometry fields, RESOURCE_EXHAUSTED past
// max_cells) and indexes the case.
absl::StatusOr<spec::ResolvedCase> CheckCase(const v1::CaseSpec& spec,
                                             const CaseLimits& limits);
absl::StatusOr<ValidatedCase> PrepareCase(spec::ResolvedCase checked,
                                          const CaseLimits& limits);

}  // namespace dynderiv::server

#endif  // DYNDERIV_SERVER_CASE_VALIDATION_H_
