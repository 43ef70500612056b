#ifndef DYNDERIV_SOLVER_STATUS_STATUS_MACROS_H_
#define DYNDERIV_SOLVER_STATUS_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

// Early returns for absl::Status and absl::StatusOr, as in most abseil
// code bases (abseil itself does not export them).
//
//   RETURN_IF_ERROR(WriteCheckpoint(path, state));
//   ASSIGN_OR_RETURN(auto grid, BuildCaseGrid(plan));
#define RETURN_IF_ERROR(expr)                                             \
  do {                                                                    \
    if (absl::Status dynderiv_status_ = (expr); !dynderiv_status_.ok()) { \
      return dynderiv_status_;                                            \
    }                                                                     \
  } while (false)

#define DYNDERIV_STATUS_CONCAT_INNER(a, b) a##b
#define DYNDERIV_STATUS_CONCAT(a, b) DYNDERIV_STATUS_CONCAT_INNER(a, b)

#define ASSIGN_OR_RETURN(lhs, expr) \
  DYNDERIV_ASSIGN_OR_RETURN_IMPL(   \
      DYNDERIV_STATUS_CONCAT(dynderiv_statusor_, __LINE__), lhs, expr)

#define DYNDERIV_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                   \
  if (!statusor.ok()) return std::move(statusor).status();  \
  lhs = std::move(statusor).value()

#endif  // DYNDERIV_SOLVER_STATUS_STATUS_MACROS_H_
