#include "solver/grid/boundary_kind.h"

#include <array>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "solver/status/field_violation.h"

namespace dynderiv::grid {
namespace {

constexpr std::array<BoundaryKind, 8> kKinds = {
    BoundaryKind::kWall,
    BoundaryKind::kFarField,
    BoundaryKind::kSupersonicInflow,
    BoundaryKind::kSupersonicOutflow,
    BoundaryKind::kSymmetry,
    BoundaryKind::kAxis,
    BoundaryKind::kPeriodic,
    BoundaryKind::kPressureOutlet};

}  // namespace

const char* BoundaryKindName(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::kWall:
      return "wall";
    case BoundaryKind::kFarField:
      return "far_field";
    case BoundaryKind::kSupersonicInflow:
      return "supersonic_inflow";
    case BoundaryKind::kSupersonicOutflow:
      return "supersonic_outflow";
    case BoundaryKind::kSymmetry:
      return "symmetry";
    case BoundaryKind::kAxis:
      return "axis";
    case BoundaryKind::kPeriodic:
      return "periodic";
    case BoundaryKind::kPressureOutlet:
      return "pressure_outlet";
    case BoundaryKind::kInterface:
      return "interface";
  }
  return "?";
}

absl::StatusOr<BoundaryKind> ParseBoundaryKind(absl::string_view key) {
  if (key == BoundaryKindName(BoundaryKind::kInterface)) {
    return InvalidField("kind", "\"interface\"",
                        absl::StrCat("one of ", BoundaryKindList(),
                                     " (block interfaces come from the grid: "
                                     "faces that coincide, or a CGNS file's "
                                     "1-to-1 connectivity)"));
  }
  for (BoundaryKind kind : kKinds) {
    if (key == BoundaryKindName(kind)) return kind;
  }
  return InvalidField("kind", absl::StrCat("\"", key, "\""),
                      absl::StrCat("one of ", BoundaryKindList()));
}

std::string BoundaryKindList() {
  return absl::StrJoin(kKinds, ", ", [](std::string* out, BoundaryKind k) {
    out->append(BoundaryKindName(k));
  });
}

}  // namespace dynderiv::grid
