#include "solver/run/flow_setup.h"

#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/flow/freestream_spec.h"

namespace dynderiv::run {
namespace {

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(message);
}

// An optional double field: absent takes the default; a given value must
// be finite and in (0, hi].
absl::StatusOr<double> Positive(const char* field, bool given, double value,
                                double fallback, double hi) {
  if (!given) return fallback;
  if (!std::isfinite(value) || value <= 0.0 || value > hi) {
    return Invalid(absl::StrFormat(
        "%s = %g must be > 0 and <= %g (leave it out for the default %g)",
        field, value, hi, fallback));
  }
  return value;
}

// An optional count: absent takes the default; a given one is in [1, hi].
absl::StatusOr<int> Count(const char* field, bool given, uint32_t value,
                          int fallback, uint32_t hi) {
  if (!given) return fallback;
  if (value < 1 || value > hi) {
    return Invalid(absl::StrFormat(
        "%s = %d is outside [1, %d] (leave it out for the default %d)", field,
        value, hi, fallback));
  }
  return static_cast<int>(value);
}

absl::Status CheckFlow(const v1::FlowSpec& flow, FlowSetup* s) {
  auto freestream = flow::FreestreamFromSpec(flow);
  if (!freestream.ok()) return freestream.status();
  s->mach = freestream->mach;
  s->gas.gamma = freestream->gamma;
  s->alpha = freestream->alpha;
  s->beta = freestream->beta;
  if (flow.model() != v1::FlowSpec::MODEL_UNSPECIFIED &&
      flow.model() != v1::FlowSpec::EULER) {
    return Invalid(
        absl::StrFormat("flow.model = %s is not available yet; use EULER",
                        v1::FlowSpec::Model_Name(flow.model())));
  }
  return absl::OkStatus();
}

absl::Status CheckNumerics(const v1::NumericsSpec& n, FlowSetup* s) {
  auto scheme =
      flow::MakeSchemeOptions(n.scheme(), n.limiter(), n.entropy_fix());
  if (!scheme.ok()) return scheme.status();
  s->scheme = *scheme;
  auto cfl = Positive("numerics.cfl", n.has_cfl(), n.cfl(), 5.0, 1e4);
  if (!cfl.ok()) return cfl.status();
  auto cfl_start = Positive("numerics.cfl_start", n.has_cfl_start(),
                            n.cfl_start(), 1.0, 1e4);
  if (!cfl_start.ok()) return cfl_start.status();
  auto drop =
      Positive("numerics.steady_residual_drop", n.has_steady_residual_drop(),
               n.steady_residual_drop(), 6.0, 15.0);
  if (!drop.ok()) return drop.status();
  auto inner_drop =
      Positive("numerics.inner_residual_drop", n.has_inner_residual_drop(),
               n.inner_residual_drop(), 3.0, 15.0);
  if (!inner_drop.ok()) return inner_drop.status();
  auto steady_max =
      Count("numerics.steady_max_iterations", n.has_steady_max_iterations(),
            n.steady_max_iterations(), 2000, 1'000'000);
  if (!steady_max.ok()) return steady_max.status();
  auto inner_max =
      Count("numerics.max_inner_iterations", n.has_max_inner_iterations(),
            n.max_inner_iterations(), 30, 10000);
  if (!inner_max.ok()) return inner_max.status();
  s->steady.cfl = *cfl;
  s->steady.cfl_start = std::min(*cfl_start, *cfl);
  s->steady.cfl_ramp_iterations =
      n.cfl_ramp_iterations() == 0 ? 50 : int(n.cfl_ramp_iterations());
  s->steady.residual_drop = *drop;
  s->steady.max_iterations = *steady_max;
  s->max_inner_iterations = *inner_max;
  s->inner_residual_drop = *inner_drop;
  if (n.threads() > 256) {
    return Invalid(absl::StrFormat("numerics.threads = %d is outside [0, 256]",
                                   n.threads()));
  }
  s->threads = int(n.threads());
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<FlowSetup> MakeFlowSetup(const v1::CaseSpec& spec,
                                        const grid::GridLimits& limits,
                                        const std::string& case_dir) {
  FlowSetup s;
  if (auto st = CheckFlow(spec.flow(), &s); !st.ok()) return st;
  if (auto st = CheckNumerics(spec.numerics(), &s); !st.ok()) return st;
  auto lref = grid::ReferenceLength(spec);
  if (!lref.ok()) return lref.status();
  s.reference_length = *lref;
  const bool section = spec.geometry().has_section();
  auto sref = grid::ReferenceArea(spec, *lref);
  if (!sref.ok()) return sref.status();
  s.reference.area = *sref / (*lref * *lref);
  s.reference.length = 1.0;
  const auto& mc = spec.reference().moment_center();
  s.moment_centre = Eigen::Vector3d(mc.x(), mc.y(), mc.z()) / *lref;
  if (!s.moment_centre.allFinite()) {
    return Invalid("reference.moment_center has a non-finite coordinate");
  }
  // A section's grid spans y = 0 to −1: the moments are taken in its
  // mid-span plane, so the axial force makes no yawing moment.
  if (section) s.moment_centre.y() = -0.5 / *lref;

  auto grid = grid::BuildCaseGrid(spec, limits, case_dir);
  if (!grid.ok()) return grid.status();
  if (grid->grid.blocks.size() != 1) {
    return Invalid(absl::StrFormat(
        "grid.plot3d_file has %d blocks; the flow solver runs single-block "
        "grids (block-to-block interfaces are not supported yet)",
        grid->grid.blocks.size()));
  }
  s.geometry_units_grid = grid->grid;
  s.grid = std::move(*grid);
  for (grid::StructuredBlock& b : s.grid.grid.blocks) {
    for (std::vector<double>* c : {&b.x(), &b.y(), &b.z()}) {
      for (double& v : *c) v /= *lref;
    }
  }
  // Only a generated half body is known to be the y >= 0 half.
  s.reference.half_body =
      spec.grid().plot3d_file().empty() && !section && spec.grid().half_body();
  return s;
}

}  // namespace dynderiv::run
