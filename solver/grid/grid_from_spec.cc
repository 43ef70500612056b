#include "solver/grid/grid_from_spec.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/flow/freestream_spec.h"
#include "solver/geometry/geometry_from_spec.h"
#include "solver/grid/block_metrics.h"
#include "solver/grid/body_of_revolution_grid.h"
#include "solver/grid/grid_quality.h"
#include "solver/grid/plot3d.h"
#include "solver/grid/section_grid.h"

namespace dynderiv::grid {
namespace {

constexpr int kMinAxial = 8, kMinCircumferential = 4, kMinNormal = 8;
constexpr int kMaxSmoothing = 10000;
constexpr uint32_t kMaxCount = 100000;

const std::set<std::string>& BoundaryKinds() {
  static const auto* kinds = new std::set<std::string>{
      "wall",     "far_field", "supersonic_inflow", "supersonic_outflow",
      "symmetry", "axis",      "periodic"};
  return *kinds;
}

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(message);
}

// A count with its default (0 = default) and its minimum.
absl::StatusOr<int> Count(const char* field, uint32_t value, int fallback,
                          int minimum) {
  if (value == 0) return fallback;
  if (value < static_cast<uint32_t>(minimum)) {
    return Invalid(absl::StrFormat(
        "grid.%s = %d: too few cells; it must be >= %d (0 for the default %d)",
        field, value, minimum, fallback));
  }
  if (value > kMaxCount) {
    return Invalid(absl::StrFormat("grid.%s = %d is more than %d cells", field,
                                   value, kMaxCount));
  }
  return static_cast<int>(value);
}

struct Resolved {
  int axial = 0, circumferential = 0, normal = 0;
  double wall_spacing = 0.0, growth_limit = 0.0, outer_distance = 0.0;
  int smoothing = 0;
};

absl::StatusOr<Resolved> ResolveGridSpec(const v1::GridSpec& g, bool section,
                                         const GridLimits& limits) {
  Resolved r;
  auto axial = Count("axial", g.axial(), section ? 128 : 64, kMinAxial);
  if (!axial.ok()) return axial.status();
  r.axial = *axial;
  r.circumferential = 1;
  if (!section) {
    auto c = Count("circumferential", g.circumferential(),
                   g.half_body() ? 48 : 96, kMinCircumferential);
    if (!c.ok()) return c.status();
    r.circumferential = *c;
  }
  auto normal = Count("normal", g.normal(), section ? 64 : 48, kMinNormal);
  if (!normal.ok()) return normal.status();
  r.normal = *normal;

  r.wall_spacing = g.wall_spacing() == 0.0 ? 1e-3 : g.wall_spacing();
  if (!std::isfinite(r.wall_spacing) || r.wall_spacing <= 0.0 ||
      r.wall_spacing > 0.1) {
    return Invalid(absl::StrFormat(
        "grid.wall_spacing = %g is outside (0, 0.1] (a fraction of "
        "reference.length)",
        g.wall_spacing()));
  }
  r.growth_limit = g.growth_limit() == 0.0 ? 1.15 : g.growth_limit();
  if (!std::isfinite(r.growth_limit) || r.growth_limit <= 1.0 ||
      r.growth_limit > 1.5) {
    return Invalid(absl::StrFormat("grid.growth_limit = %g is outside (1, 1.5]",
                                   g.growth_limit()));
  }
  r.outer_distance = g.outer_distance();
  if (!std::isfinite(r.outer_distance) || r.outer_distance < 0.0 ||
      r.outer_distance > 1000.0) {
    return Invalid(absl::StrFormat(
        "grid.outer_distance = %g is outside [0, 1000] reference lengths (0 "
        "chooses one)",
        g.outer_distance()));
  }
  if (g.smoothing_iterations() > kMaxSmoothing) {
    return Invalid(
        absl::StrFormat("grid.smoothing_iterations = %d is outside [0, %d]",
                        g.smoothing_iterations(), kMaxSmoothing));
  }
  r.smoothing = static_cast<int>(g.smoothing_iterations());
  const int64_t cells = int64_t{r.axial} * r.circumferential * r.normal;
  if (cells > limits.max_cells) {
    // Too large, not malformed: RESOURCE_EXHAUSTED, as the service reports
    // a case past its limits.
    return absl::ResourceExhaustedError(absl::StrFormat(
        "grid: %s = %d cells exceeds the configured maximum of %d cells per "
        "case",
        section
            ? absl::StrFormat("axial x normal = %d x %d", r.axial, r.normal)
            : absl::StrFormat("axial x circumferential x normal = %d x %d x %d",
                              r.axial, r.circumferential, r.normal),
        cells, limits.max_cells));
  }
  return r;
}

// FAILED_PRECONDITION from the volume check becomes a spec error.
absl::Status CheckVolumes(const StructuredGrid& grid,
                          const std::string& where) {
  std::vector<BlockMetrics> metrics;
  for (const StructuredBlock& block : grid.blocks) {
    metrics.push_back(ComputeMetrics(block));
  }
  absl::Status s = CheckPositiveVolumes(AssessQuality(grid, metrics));
  if (s.ok()) return s;
  return Invalid(absl::StrCat(where, ": ", s.message()));
}

absl::StatusOr<std::vector<BoundaryPatch>> PatchesFromSpec(
    const v1::GridSpec& g, const std::vector<StructuredBlock>& blocks) {
  if (g.boundaries_size() == 0) {
    return Invalid(
        "grid.boundaries: a grid.plot3d_file needs a boundary condition for "
        "every block face (block, face, kind)");
  }
  std::vector<BoundaryPatch> patches;
  std::set<std::pair<int, int>> seen;
  for (int n = 0; n < g.boundaries_size(); ++n) {
    const v1::BoundaryPatch& p = g.boundaries(n);
    if (p.block() >= blocks.size()) {
      return Invalid(absl::StrFormat(
          "grid.boundaries[%d].block = %d, but the file has %d block(s)", n,
          p.block(), blocks.size()));
    }
    if (p.face() == v1::BoundaryPatch::FACE_UNSPECIFIED) {
      return Invalid(absl::StrFormat(
          "grid.boundaries[%d].face is not set; use I_MIN, I_MAX, J_MIN, "
          "J_MAX, K_MIN or K_MAX",
          n));
    }
    if (!BoundaryKinds().contains(p.kind())) {
      return Invalid(absl::StrFormat(
          "grid.boundaries[%d].kind = \"%s\" is not a boundary; use wall, "
          "far_field, supersonic_inflow, supersonic_outflow, symmetry, axis "
          "or periodic",
          n, p.kind()));
    }
    const int face = p.face() - v1::BoundaryPatch::I_MIN;
    if (!seen.insert({int(p.block()), face}).second) {
      return Invalid(absl::StrFormat(
          "grid.boundaries[%d]: block %d face %s already has a condition", n,
          p.block(), v1::BoundaryPatch::Face_Name(p.face())));
    }
    patches.push_back({int(p.block()), static_cast<BlockFace>(face), p.kind()});
  }
  for (int b = 0; b < int(blocks.size()); ++b) {
    for (int face = 0; face < 6; ++face) {
      if (!seen.contains({b, face})) {
        return Invalid(absl::StrFormat(
            "grid.boundaries: block %d face %s has no boundary condition", b,
            v1::BoundaryPatch::Face_Name(static_cast<v1::BoundaryPatch::Face>(
                face + v1::BoundaryPatch::I_MIN))));
      }
    }
  }
  return patches;
}

absl::StatusOr<CaseGrid> LoadPlot3dGrid(const v1::GridSpec& g,
                                        const GridLimits& limits,
                                        const std::string& case_dir) {
  std::filesystem::path path(g.plot3d_file());
  if (path.is_relative()) path = std::filesystem::path(case_dir) / path;
  // Points bound the allocation before the cells can be counted.
  auto blocks = ReadPlot3d(path.string(), 2 * limits.max_cells + 1'000'000);
  if (!blocks.ok()) {
    return absl::Status(
        blocks.status().code(),
        absl::StrCat("grid.plot3d_file: ", blocks.status().message()));
  }
  CaseGrid result;
  result.grid.blocks = std::move(*blocks);
  if (result.grid.CellCount() > limits.max_cells) {
    return Invalid(absl::StrFormat(
        "grid.plot3d_file: %s has %d cells, more than the configured maximum "
        "of %d cells per case",
        path.string(), result.grid.CellCount(), limits.max_cells));
  }
  auto patches = PatchesFromSpec(g, result.grid.blocks);
  if (!patches.ok()) return patches.status();
  result.grid.patches = std::move(*patches);
  if (auto s = CheckVolumes(result.grid,
                            absl::StrCat("grid.plot3d_file ", path.string()));
      !s.ok()) {
    return s;
  }
  result.description = absl::StrFormat(
      "Plot3D file %s, %d block(s)", path.string(), result.grid.blocks.size());
  return result;
}

}  // namespace

absl::StatusOr<double> ReferenceLength(const v1::CaseSpec& spec) {
  const double given = spec.reference().length();
  if (given != 0.0) {
    if (!std::isfinite(given) || given < 0.0) {
      return Invalid(absl::StrFormat(
          "reference.length = %g must be > 0 (0 for the default)", given));
    }
    return given;
  }
  if (spec.grid().plot3d_file().empty() || spec.has_geometry()) {
    auto geometry = geometry::GeometryFromSpec(spec.geometry());
    if (!geometry.ok()) return geometry.status();
    return geometry->natural_length;
  }
  return Invalid(
      "reference.length is required when the grid comes from a Plot3D file "
      "without a geometry");
}

absl::StatusOr<double> ReferenceArea(const v1::CaseSpec& spec, double lref) {
  const double area = spec.reference().area();
  if (area != 0.0) {
    if (!std::isfinite(area) || area < 0.0) {
      return Invalid(absl::StrFormat(
          "reference.area = %g must be > 0 (0 for the default)", area));
    }
    return area;
  }
  return spec.geometry().has_section() ? lref * 1.0
                                       : std::numbers::pi * lref * lref / 4.0;
}

absl::StatusOr<CaseGrid> BuildCaseGrid(const v1::CaseSpec& spec,
                                       const GridLimits& limits,
                                       const std::string& case_dir) {
  const v1::GridSpec& g = spec.grid();
  if (!g.plot3d_file().empty()) return LoadPlot3dGrid(g, limits, case_dir);
  if (g.boundaries_size() > 0) {
    return Invalid(
        "grid.boundaries applies only to a grid.plot3d_file; generated grids "
        "set their own boundary conditions");
  }
  auto geometry = geometry::GeometryFromSpec(spec.geometry());
  if (!geometry.ok()) return geometry.status();
  auto lref = ReferenceLength(spec);
  if (!lref.ok()) return lref.status();
  const bool section = geometry->section != nullptr;
  auto r = ResolveGridSpec(g, section, limits);
  if (!r.ok()) return r.status();

  CaseGrid result;
  absl::StatusOr<StructuredGrid> grid;
  if (section) {
    SectionGridOptions o;
    o.around = r->axial;
    o.normal = r->normal;
    o.wall_spacing = r->wall_spacing * *lref;
    o.growth_limit = r->growth_limit;
    o.far_field_radius = r->outer_distance * *lref;
    o.smoothing_iterations = r->smoothing;
    grid = GenerateSectionGrid(*geometry->section, o);
    result.description = absl::StrFormat(
        "section O-grid, %d x %d cells (around x normal), one cell in z",
        r->axial, r->normal);
  } else {
    auto flow = flow::FreestreamFromSpec(spec.flow());
    if (!flow.ok()) return flow.status();
    BodyGridOptions o;
    o.axial = r->axial;
    o.circumferential = r->circumferential;
    o.normal = r->normal;
    o.half_body = g.half_body();
    o.wall_spacing = r->wall_spacing * *lref;
    o.growth_limit = r->growth_limit;
    o.outer_gap = r->outer_distance * *lref;
    o.smoothing_iterations = r->smoothing;
    o.mach = flow->mach;
    o.gamma = flow->gamma;
    o.reference_length = *lref;
    grid = GenerateBodyOfRevolutionGrid(*geometry->body, o);
    result.description = absl::StrFormat(
        "%s body of revolution, %s, %d x %d x %d cells (axial x "
        "circumferential x normal)",
        geometry->family,
        g.half_body() ? "half body (180 deg, symmetry planes)"
                      : "full body (360 deg, periodic seam)",
        r->axial, r->circumferential, r->normal);
  }
  if (!grid.ok()) return grid.status();
  result.grid = std::move(*grid);
  if (auto s = CheckVolumes(result.grid,
                            "the generated grid folds over"
                            " (refine grid.axial or smooth the"
                            " profile)");
      !s.ok()) {
    return s;
  }
  return result;
}

}  // namespace dynderiv::grid
