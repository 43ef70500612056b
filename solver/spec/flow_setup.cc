#include "solver/spec/flow_setup.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/spec/field_checks.h"
#include "solver/spec/freestream.h"
#include "solver/spec/geometry_from_spec.h"
#include "solver/status/status_macros.h"

namespace dynderiv::spec {
namespace {

// Registry keys of the inviscid schemes and limiters.
void CheckScheme(const v1::NumericsSpec& n, FlowSetup* s,
                 FieldViolationList& violations) {
  flow::SchemeOptions& o = s->scheme;
  if (n.scheme() == "nnd") {
    o.flux = flow::SchemeOptions::Flux::kStegerWarming;
  } else if (n.scheme() == "roe") {
    o.flux = flow::SchemeOptions::Flux::kRoe;
  } else {
    violations.Add("numerics.scheme", absl::StrCat("\"", n.scheme(), "\""),
                   "one of \"nnd\", \"roe\"");
  }
  if (n.limiter() == "minmod") {
    o.limiter = flow::SchemeOptions::Limiter::kMinmod;
  } else if (n.limiter() == "van_albada") {
    o.limiter = flow::SchemeOptions::Limiter::kVanAlbada;
  } else if (n.limiter() == "none") {
    o.limiter = flow::SchemeOptions::Limiter::kNone;
  } else {
    violations.Add("numerics.limiter", absl::StrCat("\"", n.limiter(), "\""),
                   "one of \"minmod\", \"van_albada\", \"none\" (smooth flows "
                   "only)");
  }
  o.carbuncle_fix = n.carbuncle_fix();
  if (n.carbuncle_fix() && n.scheme() != "roe") {
    violations.Add("numerics.carbuncle_fix", "true",
                   absl::StrCat("Roe's flux only (numerics.scheme \"roe\"; "
                                "it is \"",
                                n.scheme(), "\")"));
  }
  // Read by Roe's flux only; an explicit 0 is no entropy fix.
  o.entropy_fix = n.entropy_fix();
  if (n.has_entropy_fix()) {
    CheckRange(violations, "numerics.entropy_fix", n.entropy_fix(),
               Closed(0, 0.5));
  }
}

// Registry keys of the pseudo-time solvers.
void CheckInnerSolver(const v1::NumericsSpec& n, FlowSetup* s,
                      FieldViolationList& violations) {
  time::InnerSolverOptions& o = s->inner_solver;
  if (n.inner_solver() == "line_implicit") {
    o.method = time::InnerSolverOptions::Method::kLineImplicit;
  } else if (n.inner_solver() == "lu_sgs") {
    o.method = time::InnerSolverOptions::Method::kLuSgs;
  } else if (n.inner_solver() == "newton_krylov") {
    o.method = time::InnerSolverOptions::Method::kNewtonKrylov;
    time::NewtonKrylovOptions& nk = o.newton_krylov;
    CheckCount(violations, "numerics.krylov_dimension", n.krylov_dimension(), 1,
               200);
    nk.krylov_dimension = int(n.krylov_dimension());
    CheckRange(violations, "numerics.cfl_growth", n.cfl_growth(), Closed(0, 4));
    nk.cfl_growth = n.cfl_growth();
    CheckRange(violations, "numerics.cfl_max", n.cfl_max(),
               Closed(std::max(n.cfl(), 1e-300), 1e8));
    nk.cfl_max = n.cfl_max();
    CheckRange(violations, "numerics.newton_switch", n.newton_switch(),
               Closed(0, 0.99));
    nk.newton_switch = n.newton_switch();
    // A solver constant: each Newton iteration's linear solve stops at a
    // tenth of its residual (Eisenstat–Walker's η ≤ 0.1 regime); tighter
    // solves cost Krylov vectors without making the Newton iterations
    // fewer while the pseudo-time term is still large. (Where Newton
    // stalls the solver tightens it itself: newton_krylov_solver.h.)
    nk.linear_tolerance = 0.1;
  } else {
    violations.Add("numerics.inner_solver",
                   absl::StrCat("\"", n.inner_solver(), "\""),
                   "one of \"line_implicit\", \"newton_krylov\", \"lu_sgs\"");
  }
  if (n.line_order() == "planes" || n.line_order() == "colours") {
    o.line.plane_order = n.line_order() == "planes";
  } else {
    violations.Add("numerics.line_order",
                   absl::StrCat("\"", n.line_order(), "\""),
                   "one of \"colours\", \"planes\"");
  }
  CheckCount(violations, "numerics.line_sweeps", n.line_sweeps(), 1, 20);
  o.line.sweeps = int(n.line_sweeps());
  CheckCount(violations, "numerics.operator_refresh", n.operator_refresh(), 1,
             100);
  o.line.refresh_interval = int(n.operator_refresh());
  // A solver constant, not a case setting: a cell's density and pressure
  // change by at most a fifth per iteration (SU2 limits its updates the
  // same way), which only the first iterations from a uniform start meet.
  o.line.max_relative_change = 0.2;
}

// How each physical step starts and when its inner iterations stop, beyond
// the residual.
void CheckDualTime(const v1::NumericsSpec& n, FlowSetup* s,
                   FieldViolationList& violations) {
  CheckRange(violations, "numerics.inner_load_tolerance",
             n.inner_load_tolerance(), Closed(0, 1));
  s->inner_load_tolerance = n.inner_load_tolerance();
  if (n.step_start() == "extrapolate") {
    s->extrapolate_start = true;
  } else if (n.step_start() == "previous") {
    s->extrapolate_start = false;
  } else {
    violations.Add("numerics.step_start",
                   absl::StrCat("\"", n.step_start(), "\""),
                   "one of \"extrapolate\", \"previous\"");
  }
}

void CheckNumerics(const v1::NumericsSpec& n, FlowSetup* s,
                   FieldViolationList& violations) {
  CheckScheme(n, s, violations);
  CheckRange(violations, "numerics.cfl", n.cfl(), OpenClosed(0, 1e4));
  CheckRange(violations, "numerics.cfl_start", n.cfl_start(),
             OpenClosed(0, 1e4));
  CheckCount(violations, "numerics.cfl_ramp_iterations",
             n.cfl_ramp_iterations(), 0, 100000);
  CheckRange(violations, "numerics.steady_residual_drop",
             n.steady_residual_drop(), OpenClosed(0, 15));
  CheckRange(violations, "numerics.inner_residual_drop",
             n.inner_residual_drop(), OpenClosed(0, 15));
  CheckCount(violations, "numerics.steady_max_iterations",
             n.steady_max_iterations(), 1, 1'000'000);
  CheckCount(violations, "numerics.max_inner_iterations",
             n.max_inner_iterations(), 1, 10000);
  CheckCount(violations, "numerics.threads", n.threads(), 0, 256);
  CheckInnerSolver(n, s, violations);
  CheckDualTime(n, s, violations);
  s->steady.cfl = n.cfl();
  s->steady.cfl_start = std::min(n.cfl_start(), n.cfl());
  s->steady.cfl_ramp_iterations = int(n.cfl_ramp_iterations());
  s->steady.residual_drop = n.steady_residual_drop();
  s->steady.max_iterations = int(n.steady_max_iterations());
  s->max_inner_iterations = int(n.max_inner_iterations());
  s->inner_residual_drop = n.inner_residual_drop();
  s->threads = int(n.threads());
}

// The laminar transport of flow.model LAMINAR and RANS_SA. REQUIRES: s->mach
// and s->gas set (or a violation already listed for them).
void CheckViscous(const v1::FlowSpec& f, FlowSetup* s,
                  FieldViolationList& violations) {
  bool re = f.reynolds() != 0.0;
  if (!re) {
    violations.Add("flow.reynolds", "(absent)",
                   "is required for flow.model LAMINAR and RANS_SA, in (0, "
                   "1e+10] "
                   "(based on reference.length)");
  } else {
    re = CheckRange(violations, "flow.reynolds", f.reynolds(),
                    OpenClosed(0, 1e10));
  }
  const bool t = CheckRange(violations, "flow.temperature_k", f.temperature_k(),
                            OpenClosed(0, 5000));
  const bool pr =
      CheckRange(violations, "flow.prandtl", f.prandtl(), OpenClosed(0, 100));
  const bool tw = CheckRange(violations, "flow.wall_temperature_ratio",
                             f.wall_temperature_ratio(), Closed(0, 100));
  if (!(re && t && pr && tw) || !(s->mach > 0.0)) return;
  flow::ViscousModel m;
  m.reynolds = f.reynolds();
  m.prandtl = f.prandtl();
  m.law = flow::ViscousModel::Law::kSutherland;
  m.sutherland_ratio = flow::kSutherlandAirKelvin / f.temperature_k();
  m.theta_inf = 1.0 / (s->gas.gamma * s->mach * s->mach);
  m.wall_temperature_ratio = f.wall_temperature_ratio();
  s->viscous = m;
  s->scheme.fix_linear_waves = false;
}

}  // namespace

absl::StatusOr<FlowSetup> MakeFlowSetup(const v1::CaseSpec& spec) {
  FlowSetup s;
  FieldViolationList violations;
  auto freestream = FreestreamFromSpec(spec.flow());
  if (violations.Add(freestream.status())) {
    s.mach = freestream->mach;
    s.gas.gamma = freestream->gamma;
    s.alpha = freestream->alpha;
    s.beta = freestream->beta;
  }
  const v1::FlowSpec::Model model = spec.flow().model();
  if (model == v1::FlowSpec::LAMINAR || model == v1::FlowSpec::RANS_SA) {
    CheckViscous(spec.flow(), &s, violations);
    s.turbulent = model == v1::FlowSpec::RANS_SA;
    if (s.viscous) {
      s.viscous->sa_compressibility_correction =
          s.turbulent && spec.flow().sa_compressibility_correction();
      s.viscous->sa_ft2 = !spec.flow().has_sa_ft2() || spec.flow().sa_ft2();
    }
  } else if (model != v1::FlowSpec::EULER) {
    violations.Add("flow.model", v1::FlowSpec::Model_Name(model),
                   "EULER, LAMINAR or RANS_SA");
  }
  if (spec.flow().sa_compressibility_correction() &&
      model != v1::FlowSpec::RANS_SA) {
    violations.Add("flow.sa_compressibility_correction", "true",
                   absl::StrCat("corrects the Spalart–Allmaras model: it needs "
                                "flow.model RANS_SA, not ",
                                v1::FlowSpec::Model_Name(model)));
  }
  if (spec.flow().has_sa_ft2() && model != v1::FlowSpec::RANS_SA) {
    violations.Add("flow.sa_ft2", spec.flow().sa_ft2() ? "true" : "false",
                   absl::StrCat("is a term of the Spalart–Allmaras model: it "
                                "needs flow.model RANS_SA, not ",
                                v1::FlowSpec::Model_Name(model)));
  }
  CheckNumerics(spec.numerics(), &s, violations);
  auto lref = ReferenceLength(spec);
  if (violations.Add(lref.status())) {
    s.reference_length = *lref;
    auto sref = ReferenceArea(spec, *lref);
    if (violations.Add(sref.status())) {
      s.reference_area = *sref;
      s.reference.area = *sref / (*lref * *lref);
    }
  }
  s.reference.length = 1.0;
  const auto& mc = spec.reference().moment_center();
  s.moment_centre = Eigen::Vector3d(mc.x(), mc.y(), mc.z());
  if (!s.moment_centre.allFinite()) {
    violations.Add("reference.moment_center",
                   absl::StrFormat("(%g, %g, %g)", mc.x(), mc.y(), mc.z()),
                   "every coordinate must be finite");
  }
  if (!violations.empty()) return violations.ToStatus();
  s.moment_centre /= s.reference_length;
  // A section's or a plate's grid spans y = −1 to 0: the moments are taken in
  // its mid-span plane, so the axial force makes no yawing moment.
  if (IsTwoDimensional(spec.geometry())) {
    s.moment_centre.y() = -0.5 / s.reference_length;
  }
  // A generated half body is the y >= 0 half; a loaded grid is one when
  // BuildFlowGrid finds it so.
  s.reference.half_body = !LoadsGrid(spec.grid()) &&
                          !IsTwoDimensional(spec.geometry()) &&
                          spec.grid().half_body();
  return s;
}

absl::Status BuildFlowGrid(const v1::CaseSpec& spec, const GridLimits& limits,
                           const GridFiles& files, FlowSetup& setup) {
  ASSIGN_OR_RETURN(auto grid, BuildCaseGrid(spec, limits, files));
  // A loaded body grid is the y >= 0 half of a body symmetric about the
  // pitch plane when it has symmetry patches and no point below y = 0 (the
  // loads are then doubled, as for a generated half body).
  if (LoadsGrid(spec.grid()) && !IsTwoDimensional(spec.geometry())) {
    bool symmetry = false;
    for (const grid::BoundaryPatch& p : grid.grid.patches) {
      symmetry = symmetry || p.kind == grid::BoundaryKind::kSymmetry;
    }
    double y_min = 0.0, extent = 0.0;
    for (const grid::StructuredBlock& b : grid.grid.blocks) {
      for (double y : b.y()) y_min = std::min(y_min, y);
      for (double z : b.z()) extent = std::max(extent, std::abs(z));
    }
    setup.reference.half_body = symmetry && y_min >= -1e-9 * extent;
  }
  setup.geometry_units_grid = grid.grid;
  setup.grid = std::move(grid);
  const double lref = setup.reference_length;
  for (grid::StructuredBlock& b : setup.grid.grid.blocks) {
    for (std::vector<double>* c : {&b.x(), &b.y(), &b.z()}) {
      for (double& v : *c) v /= lref;
    }
  }
  return absl::OkStatus();
}

}  // namespace dynderiv::spec
