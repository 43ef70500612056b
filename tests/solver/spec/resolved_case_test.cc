// The one resolution of a case: every violation at once, explicit values
// kept, one canonical form for the fingerprint and the dedup hash.
#include "solver/spec/resolved_case.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solver/spec/case_file.h"
#include "solver/status/field_violation.h"

namespace dynderiv::spec {
namespace {

using ::testing::HasSubstr;

v1::CaseSpec Parse(const std::string& json) {
  auto spec = ParseCaseJson(json, "test");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return spec.ok() ? *spec : v1::CaseSpec();
}

const char kSection[] =
    R"("geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                                "chord": 1}},
       "grid": {"axial": 32, "normal": 16, "wall_spacing": 0.02,
                "growth_limit": 1.3, "outer_distance": 3})";

// The section with a first cell fine enough for a viscous case (y+ about
// 0.3 at Re = 1e5; kSection's 0.02 would be refused at 65).
const char kViscousSection[] =
    R"("geometry": {"section": {"shape": "DIAMOND", "thickness_ratio": 0.03,
                                "chord": 1}},
       "grid": {"axial": 32, "normal": 48, "wall_spacing": 1e-4,
                "growth_limit": 1.3, "outer_distance": 3})";

ResolveOptions NoGrid() {
  ResolveOptions o;
  o.build_grid = false;
  return o;
}

TEST(ResolvedCaseTest, ThreeBadFieldsAreNamedTogether) {
  const v1::CaseSpec spec = Parse(absl::StrCat("{", kSection,
                                               R"(, "flow": {"mach": -2},
          "motion": {"pitch": {"amplitude_deg": 50, "reduced_frequency": 0.1}},
          "numerics": {"cfl": -1}})"));
  auto r = ResolveCase(spec, NoGrid());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  const auto v = FieldViolationsOf(r.status());
  ASSERT_EQ(v.size(), 3u) << r.status();
  std::set<std::string> paths;
  for (const auto& x : v) paths.insert(x.path);
  EXPECT_EQ(paths,
            (std::set<std::string>{"flow.mach", "motion.pitch.amplitude_deg",
                                   "numerics.cfl"}));
  EXPECT_THAT(r.status().message(), HasSubstr("3 fields are invalid"));
  EXPECT_THAT(r.status().message(), HasSubstr("flow.mach = -2"));
}

TEST(ResolvedCaseTest, InnerSolverFieldsAreCheckedAndDefaulted) {
  auto bad =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_solver": "gmres", "line_sweeps": 0,
                       "operator_refresh": 1000}})")),
                  NoGrid());
  ASSERT_FALSE(bad.ok());
  std::set<std::string> paths;
  for (const auto& x : FieldViolationsOf(bad.status())) paths.insert(x.path);
  EXPECT_EQ(paths, (std::set<std::string>{"numerics.inner_solver",
                                          "numerics.line_sweeps",
                                          "numerics.operator_refresh"}));
  EXPECT_THAT(bad.status().message(),
              HasSubstr("one of \"line_implicit\", \"newton_krylov\", "
                        "\"lu_sgs\""));
  auto omitted = ResolveCase(
      Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2}})")),
      NoGrid());
  ASSERT_TRUE(omitted.ok()) << omitted.status();
  EXPECT_EQ(omitted->flow.inner_solver.method,
            time::InnerSolverOptions::Method::kNewtonKrylov);
  EXPECT_EQ(omitted->flow.inner_solver.line.sweeps, 2);
  EXPECT_EQ(omitted->flow.inner_solver.line.refresh_interval, 10);
  auto lusgs =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_solver": "lu_sgs"}})")),
                  NoGrid());
  ASSERT_TRUE(lusgs.ok()) << lusgs.status();
  EXPECT_EQ(lusgs->flow.inner_solver.method,
            time::InnerSolverOptions::Method::kLuSgs);
  EXPECT_NE(lusgs->fingerprint, omitted->fingerprint);
}

// The issue's bad inputs: a Krylov dimension of 0 or 1000, a negative CFL
// growth (and a cap below the CFL), each refused naming the field.
TEST(ResolvedCaseTest, NewtonKrylovFieldsAreCheckedAndDefaulted) {
  for (const char* dimension : {"0", "1000"}) {
    auto bad = ResolveCase(
        Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_solver": "newton_krylov", "krylov_dimension": )",
                           dimension, R"(, "cfl_growth": -1, "cfl": 50,
                       "cfl_max": 10, "newton_switch": 1}})")),
        NoGrid());
    ASSERT_FALSE(bad.ok());
    std::set<std::string> paths;
    for (const auto& x : FieldViolationsOf(bad.status())) paths.insert(x.path);
    EXPECT_EQ(paths, (std::set<std::string>{
                         "numerics.krylov_dimension", "numerics.cfl_growth",
                         "numerics.cfl_max", "numerics.newton_switch"}))
        << bad.status();
    EXPECT_THAT(
        bad.status().message(),
        HasSubstr(absl::StrCat("numerics.krylov_dimension = ", dimension)));
    EXPECT_THAT(bad.status().message(), HasSubstr("numerics.cfl_growth = -1"));
  }
  auto omitted =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_solver": "newton_krylov"}})")),
                  NoGrid());
  ASSERT_TRUE(omitted.ok()) << omitted.status();
  const time::InnerSolverOptions& o = omitted->flow.inner_solver;
  EXPECT_EQ(o.method, time::InnerSolverOptions::Method::kNewtonKrylov);
  EXPECT_EQ(o.newton_krylov.krylov_dimension, 10);
  EXPECT_EQ(o.newton_krylov.cfl_growth, 1.0);
  EXPECT_EQ(o.newton_krylov.cfl_max, 1000.0);
  EXPECT_EQ(o.newton_krylov.newton_switch, 0.9);
  EXPECT_EQ(o.line.sweeps, 2);  // the preconditioner's
  // newton_krylov is the default: the same case as one naming it.
  auto by_default = ResolveCase(
      Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2}})")),
      NoGrid());
  ASSERT_TRUE(by_default.ok());
  EXPECT_EQ(by_default->fingerprint, omitted->fingerprint);
  // The Krylov fields belong to newton_krylov cases alone: a line-implicit
  // case's stored spec (and so its fingerprint) does not gain them.
  auto line =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_solver": "line_implicit"}})")),
                  NoGrid());
  ASSERT_TRUE(line.ok());
  EXPECT_FALSE(line->spec.numerics().has_krylov_dimension());
  EXPECT_FALSE(line->spec.numerics().has_cfl_growth());
}

TEST(ResolvedCaseTest, DualTimeControlsAreCheckedAndDefaulted) {
  auto bad =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"inner_load_tolerance": -0.1,
                       "step_start": "zero"}})")),
                  NoGrid());
  ASSERT_FALSE(bad.ok());
  std::set<std::string> paths;
  for (const auto& x : FieldViolationsOf(bad.status())) paths.insert(x.path);
  EXPECT_EQ(paths, (std::set<std::string>{"numerics.inner_load_tolerance",
                                          "numerics.step_start"}));
  EXPECT_THAT(bad.status().message(),
              HasSubstr("one of \"extrapolate\", \"previous\""));
  auto omitted = ResolveCase(
      Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2}})")),
      NoGrid());
  ASSERT_TRUE(omitted.ok()) << omitted.status();
  EXPECT_TRUE(omitted->flow.extrapolate_start);
  EXPECT_EQ(omitted->flow.inner_load_tolerance, 1e-3);
  auto round_one =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"step_start": "previous",
                       "inner_load_tolerance": 0}})")),
                  NoGrid());
  ASSERT_TRUE(round_one.ok()) << round_one.status();
  EXPECT_FALSE(round_one->flow.extrapolate_start);
  EXPECT_EQ(round_one->flow.inner_load_tolerance, 0.0);
  EXPECT_NE(round_one->fingerprint, omitted->fingerprint);
}

// flow.model LAMINAR: the Reynolds number required, the transport
// properties checked, Sutherland's law at the case's temperature.
TEST(ResolvedCaseTest, LaminarFieldsAreCheckedAndDefaulted) {
  auto bad =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2,
          "model": "LAMINAR", "temperature_k": -5, "prandtl": -1,
          "wall_temperature_ratio": -2}})")),
                  NoGrid());
  ASSERT_FALSE(bad.ok());
  std::set<std::string> paths;
  for (const auto& x : FieldViolationsOf(bad.status())) paths.insert(x.path);
  EXPECT_EQ(paths, (std::set<std::string>{"flow.reynolds", "flow.temperature_k",
                                          "flow.prandtl",
                                          "flow.wall_temperature_ratio"}));
  EXPECT_THAT(bad.status().message(),
              HasSubstr("flow.reynolds = (absent): is required"));
  EXPECT_THAT(bad.status().message(), HasSubstr("flow.temperature_k = -5"));
  auto negative =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2,
          "model": "LAMINAR", "reynolds": -1e5}})")),
                  NoGrid());
  ASSERT_FALSE(negative.ok());
  EXPECT_THAT(negative.status().message(), HasSubstr("flow.reynolds = -1"));
  auto ok = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, R"(, "flow": {"mach": 2,
          "model": "LAMINAR", "reynolds": 1e5}})")),
      NoGrid());
  ASSERT_TRUE(ok.ok()) << ok.status();
  ASSERT_TRUE(ok->flow.viscous.has_value());
  const flow::ViscousModel& m = *ok->flow.viscous;
  EXPECT_EQ(m.reynolds, 1e5);
  EXPECT_EQ(m.prandtl, 0.72);
  EXPECT_DOUBLE_EQ(m.sutherland_ratio, 110.4 / 288.15);
  EXPECT_DOUBLE_EQ(m.theta_inf, 1.0 / (1.4 * 4.0));
  EXPECT_EQ(m.WallTheta(), 0.0);  // adiabatic
  // Roe by default, its entropy fix on the acoustic waves only.
  EXPECT_EQ(ok->spec.numerics().scheme(), "roe");
  EXPECT_EQ(ok->flow.scheme.flux, flow::SchemeOptions::Flux::kRoe);
  EXPECT_FALSE(ok->flow.scheme.fix_linear_waves);
  // Sutherland: μ/μ∞ = 1 at T∞, and at 2T∞ 2^{3/2}(1 + s)/(2 + s).
  EXPECT_DOUBLE_EQ(m.Viscosity(m.theta_inf), 1.0);
  const double s = 110.4 / 288.15;
  EXPECT_NEAR(m.Viscosity(2.0 * m.theta_inf),
              std::pow(2.0, 1.5) * (1.0 + s) / (2.0 + s), 1e-14);
  auto euler = ResolveCase(
      Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2}})")),
      NoGrid());
  ASSERT_TRUE(euler.ok());
  EXPECT_FALSE(euler->flow.viscous.has_value());
  EXPECT_EQ(euler->spec.numerics().scheme(), "nnd");
  EXPECT_TRUE(euler->flow.scheme.fix_linear_waves);
  auto rans = ResolveCase(Parse(absl::StrCat("{", kViscousSection,
                                             R"(, "flow": {"mach": 2,
          "model": "RANS_SA", "reynolds": 1e6}})")),
                          NoGrid());
  ASSERT_TRUE(rans.ok()) << rans.status();
  EXPECT_TRUE(rans->flow.turbulent);
  ASSERT_TRUE(rans->flow.viscous.has_value());
  EXPECT_EQ(rans->flow.viscous->reynolds, 1e6);
  EXPECT_EQ(rans->spec.numerics().scheme(), "roe");
  EXPECT_FALSE(euler->flow.turbulent);
}

// SA-comp is a RANS_SA option, refused for the others, and a different
// case from the standard model.
TEST(ResolvedCaseTest, CompressibilityCorrectionNeedsSpalartAllmaras) {
  auto laminar = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, R"(, "flow": {"mach": 2,
          "model": "LAMINAR", "reynolds": 1e6,
          "sa_compressibility_correction": true}})")),
      NoGrid());
  ASSERT_FALSE(laminar.ok());
  EXPECT_THAT(laminar.status().message(),
              HasSubstr("flow.sa_compressibility_correction = true"));
  EXPECT_THAT(laminar.status().message(), HasSubstr("not LAMINAR"));
  const std::string rans = R"(, "flow": {"mach": 2, "model": "RANS_SA",
      "reynolds": 1e6)";
  auto standard = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, rans, "}}")), NoGrid());
  auto corrected = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, rans,
                         R"(, "sa_compressibility_correction": true}})")),
      NoGrid());
  ASSERT_TRUE(standard.ok()) << standard.status();
  ASSERT_TRUE(corrected.ok()) << corrected.status();
  EXPECT_FALSE(standard->flow.viscous->sa_compressibility_correction);
  EXPECT_TRUE(corrected->flow.viscous->sa_compressibility_correction);
  EXPECT_NE(standard->fingerprint, corrected->fingerprint);
}

// ft2 stays unless a RANS_SA case drops it; any other model is told that
// it has no such term.
TEST(ResolvedCaseTest, Ft2IsATermOfSpalartAllmaras) {
  const std::string rans = R"(, "flow": {"mach": 2, "model": "RANS_SA",
      "reynolds": 1e6)";
  auto standard = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, rans, "}}")), NoGrid());
  auto noft2 = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, rans, R"(, "sa_ft2": false}})")),
      NoGrid());
  ASSERT_TRUE(standard.ok()) << standard.status();
  ASSERT_TRUE(noft2.ok()) << noft2.status();
  EXPECT_TRUE(standard->flow.viscous->sa_ft2);
  EXPECT_FALSE(noft2->flow.viscous->sa_ft2);
  EXPECT_NE(standard->fingerprint, noft2->fingerprint);
  auto laminar = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, R"(, "flow": {"mach": 2,
          "model": "LAMINAR", "reynolds": 1e6, "sa_ft2": false}})")),
      NoGrid());
  ASSERT_FALSE(laminar.ok());
  EXPECT_THAT(laminar.status().message(), HasSubstr("flow.sa_ft2 = false"));
  EXPECT_THAT(laminar.status().message(), HasSubstr("not LAMINAR"));
}

// Roe's flux takes Rusanov's at shocks unless the spec says false (the
// option is part of the case: a different fingerprint); NND has no such
// option, and asking for it there is refused.
TEST(ResolvedCaseTest, CarbuncleFixIsRoesOnly) {
  const std::string laminar = R"(, "flow": {"mach": 2, "model": "LAMINAR",
      "reynolds": 1e6})";
  auto fixed = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, laminar, "}")), NoGrid());
  auto plain = ResolveCase(
      Parse(absl::StrCat("{", kViscousSection, laminar,
                         R"(, "numerics": {"carbuncle_fix": false}})")),
      NoGrid());
  ASSERT_TRUE(fixed.ok()) << fixed.status();
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(fixed->flow.scheme.flux, flow::SchemeOptions::Flux::kRoe);
  EXPECT_TRUE(fixed->flow.scheme.carbuncle_fix);  // the default
  EXPECT_FALSE(plain->flow.scheme.carbuncle_fix);
  EXPECT_NE(plain->fingerprint, fixed->fingerprint);
  // The Euler default, NND, gets no fix and may say false.
  auto euler = ResolveCase(Parse(absl::StrCat("{", kViscousSection, R"(,
      "flow": {"mach": 2}, "numerics": {"carbuncle_fix": false}})")),
                           NoGrid());
  ASSERT_TRUE(euler.ok()) << euler.status();
  EXPECT_FALSE(euler->flow.scheme.carbuncle_fix);
  auto nnd = ResolveCase(Parse(absl::StrCat("{", kViscousSection, laminar,
                                            R"(, "numerics": {"scheme": "nnd",
                             "carbuncle_fix": true}})")),
                         NoGrid());
  ASSERT_FALSE(nnd.ok());
  EXPECT_EQ(nnd.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(nnd.status().message(),
              HasSubstr("numerics.carbuncle_fix = true"));
  EXPECT_THAT(nnd.status().message(), HasSubstr("\"nnd\""));
}

// The finned grid clusters its cells at the body's wall only: beside a fin
// they are the circumferential spacing (y⁺ 146 on average, 1524 at most on
// the Basic Finner at Re_d 1e6, measured), so a viscous finned body is
// refused before it runs, naming the model; Euler runs.
TEST(ResolvedCaseTest, ViscousFinnedBodyIsRefused) {
  const std::string finner = R"({"geometry": {"finned_body": {
      "cone_cylinder": {"diameter": 1, "nose_length_calibers": 2.84,
                        "total_length_calibers": 10},
      "fins": {"count": 4, "root_chord": 1, "span": 1}}},
      "grid": {"axial": 48, "circumferential": 16, "normal": 40,
               "half_body": true, "growth_limit": 1.3},)";
  auto rans =
      ResolveCase(Parse(finner + R"("flow": {"mach": 2.375, "model": "RANS_SA",
          "reynolds": 1e6}})"),
                  NoGrid());
  ASSERT_FALSE(rans.ok());
  EXPECT_EQ(rans.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(rans.status().message(),
              HasSubstr("flow.model = RANS_SA: with geometry.finned_body"));
  auto euler =
      ResolveCase(Parse(finner + R"("flow": {"mach": 2.375}})"), NoGrid());
  EXPECT_TRUE(euler.ok()) << euler.status();
}

TEST(ResolvedCaseTest, ExplicitEntropyFixZeroRunsWithoutOne) {
  auto zero =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"scheme": "roe", "entropy_fix": 0,
                       "cfl_ramp_iterations": 0}})")),
                  NoGrid());
  ASSERT_TRUE(zero.ok()) << zero.status();
  EXPECT_EQ(zero->flow.scheme.flux, flow::SchemeOptions::Flux::kRoe);
  EXPECT_EQ(zero->flow.scheme.entropy_fix, 0.0);
  EXPECT_EQ(zero->flow.steady.cfl_ramp_iterations, 0);
  auto omitted =
      ResolveCase(Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2},
          "numerics": {"scheme": "roe"}})")),
                  NoGrid());
  ASSERT_TRUE(omitted.ok()) << omitted.status();
  EXPECT_EQ(omitted->flow.scheme.entropy_fix, 0.1);
  EXPECT_EQ(omitted->flow.steady.cfl_ramp_iterations, 50);
  EXPECT_NE(zero->fingerprint, omitted->fingerprint);
}

TEST(ResolvedCaseTest, AnExplicitDefaultAndAnOmittedFieldAreTheSameCase) {
  const std::string flow = R"(, "flow": {"mach": 2},
      "motion": {"pitch": {"amplitude_deg": 1, "reduced_frequency": 0.1}})";
  auto omitted =
      ResolveCase(Parse(absl::StrCat("{", kSection, flow, "}")), NoGrid());
  auto spelled = ResolveCase(Parse(absl::StrCat("{", kSection, flow, R"(,
          "name": "another label", "tags": ["x"],
          "reference": {"length": 1, "area": 1},
          "numerics": {"cfl": 20, "scheme": "nnd", "limiter": "minmod",
                       "steps_per_cycle": 60, "threads": 2,
                       "checkpoint_interval": 7},
          "identification": {"min_cycles": 2, "max_cycles": 8,
                             "normalization": "L_OVER_V"}})")),
                             NoGrid());
  ASSERT_TRUE(omitted.ok()) << omitted.status();
  ASSERT_TRUE(spelled.ok()) << spelled.status();
  EXPECT_EQ(omitted->canonical_bytes, spelled->canonical_bytes);
  EXPECT_EQ(omitted->fingerprint, spelled->fingerprint);
  auto other = ResolveCase(
      Parse(absl::StrCat("{", kSection, flow, R"(, "numerics": {"cfl": 6}})")),
      NoGrid());
  ASSERT_TRUE(other.ok());
  EXPECT_NE(other->fingerprint, omitted->fingerprint);
  // The resolved spec resolves to itself: a daemon stores it, its worker
  // resolves it again.
  auto again = ResolveCase(omitted->spec, NoGrid());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->canonical_bytes, omitted->canonical_bytes);
  EXPECT_EQ(again->spec.SerializeAsString(), omitted->spec.SerializeAsString());
}

TEST(ResolvedCaseTest, TheGridIsBuiltOnlyWhenAsked) {
  const v1::CaseSpec spec =
      Parse(absl::StrCat("{", kSection, R"(, "flow": {"mach": 2}})"));
  auto cheap = ResolveCase(spec, NoGrid());
  ASSERT_TRUE(cheap.ok());
  EXPECT_FALSE(cheap->grid_built);
  EXPECT_TRUE(cheap->flow.grid.grid.blocks.empty());
  ASSERT_TRUE(BuildGrid(*cheap, GridLimits(), GridFiles()).ok());
  EXPECT_TRUE(cheap->grid_built);
  EXPECT_EQ(cheap->flow.grid.grid.CellCount(), 32 * 16);
  auto full = ResolveCase(spec, ResolveOptions());
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(full->flow.grid.grid.CellCount(), 32 * 16);
  GridLimits small;
  small.max_cells = 100;
  ResolveOptions limited;
  limited.grid_limits = small;
  EXPECT_EQ(ResolveCase(spec, limited).status().code(),
            absl::StatusCode::kResourceExhausted);
}

TEST(ResolvedCaseTest, EstimatesAreThoseOfTheGeometry) {
  const v1::CaseSpec body = Parse(R"({"name": "c",
      "geometry": {"sharp_cone": {"half_angle_deg": 10, "length": 1}},
      "flow": {"mach": 5}, "reference": {"moment_center": {"x": 0.6}}})");
  auto e = ResolveCase(body, NoGrid());
  ASSERT_TRUE(e.ok()) << e.status();
  ASSERT_EQ(e->estimates.size(), 2u);
  EXPECT_EQ(e->estimates[0].theory, "slender_body");
  EXPECT_EQ(e->estimates[1].theory, "newtonian");
  v1::CaseSpec subsonic = body;
  subsonic.mutable_flow()->set_mach(0.8);
  auto s = ResolveCase(subsonic, NoGrid());
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_TRUE(s->estimates.empty());
  v1::CaseSpec bad = body;
  bad.mutable_geometry()->mutable_sharp_cone()->set_half_angle_deg(70);
  const auto v = FieldViolationsOf(ResolveCase(bad, NoGrid()).status());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "geometry.sharp_cone.half_angle_deg");
}

TEST(ResolvedCaseTest, FlatPlateRunsSteadyAtZeroIncidenceOnly) {
  auto bad = ResolveCase(
      Parse(R"({"geometry": {"flat_plate": {"length": 2, "height": 500,
                                            "leading_edge_spacing": 0.5}},
                "flow": {"mach": 0.3, "model": "LAMINAR", "reynolds": 1e5}})"),
      NoGrid());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(),
              HasSubstr("geometry.flat_plate.height = 500"));
  EXPECT_THAT(bad.status().message(),
              HasSubstr("geometry.flat_plate.leading_edge_spacing = 0.5"));
  auto moving = ResolveCase(Parse(R"({"geometry": {"flat_plate": {"length": 1}},
                "grid": {"outer_distance": 4},
                "flow": {"mach": 0.3, "alpha_deg": 2, "model": "LAMINAR",
                         "reynolds": 1e5},
                "motion": {"pitch": {"amplitude_deg": 1,
                                     "reduced_frequency": 0.1}}})"),
                            ResolveOptions());
  ASSERT_FALSE(moving.ok());
  std::set<std::string> paths;
  for (const auto& x : FieldViolationsOf(moving.status())) paths.insert(x.path);
  EXPECT_EQ(paths, (std::set<std::string>{"motion", "flow.alpha_deg",
                                          "grid.outer_distance"}))
      << moving.status();
  EXPECT_THAT(moving.status().message(),
              HasSubstr("a flat plate runs steady only"));
  auto ok = ResolveCase(Parse(R"({"geometry": {"flat_plate": {"length": 2}},
                "flow": {"mach": 0.3, "model": "LAMINAR", "reynolds": 1e5}})"),
                        ResolveOptions());
  ASSERT_TRUE(ok.ok()) << ok.status();
  // Defaults: 96 cells along, 64 up, 1e-4 Lref at the wall; the plate's
  // length is Lref and the area Lref × the unit span.
  EXPECT_EQ(ok->spec.grid().axial(), 96u);
  EXPECT_EQ(ok->spec.grid().normal(), 64u);
  EXPECT_EQ(ok->spec.grid().wall_spacing(), 1e-4);
  EXPECT_EQ(ok->spec.geometry().flat_plate().upstream_length(), 0.5);
  EXPECT_EQ(ok->spec.reference().length(), 2.0);
  EXPECT_EQ(ok->spec.reference().area(), 2.0);
  EXPECT_TRUE(ok->estimates.empty());
  const grid::StructuredBlock& b = ok->flow.grid.grid.blocks[0];
  EXPECT_EQ(b.nk(), 65);
  // In reference lengths: the first cell 1e-4 high, the plate to x = 1.
  EXPECT_NEAR(b.Point(0, 0, 1).z(), 1e-4, 1e-15);
  EXPECT_NEAR(b.Point(b.ni() - 1, 0, 0).x(), 1.0, 1e-15);
}

// grid.target_y_plus sets the wall spacing from the flat-plate estimate;
// a spacing too coarse for a viscous case is refused (y+ > 30) or warned
// of (y+ > 1). Blasius at Re = 1e6: Cf = 0.664e-3, so y+ = 1 is
// Δs = 1/(1e6·√(0.332e-3)) = 5.488e-5.
TEST(ResolvedCaseTest, RansWithAWakeSaysHowFarItsBasePressureIsChecked) {
  auto body = [](const std::string& flow) {
    return absl::StrCat(R"({"geometry": {"cone_cylinder": {"diameter": 1,
        "nose_length_calibers": 2.84, "total_length_calibers": 6}},
        "grid": {"axial": 32, "circumferential": 4, "normal": 48,
                 "half_body": true, "target_y_plus": 1, "growth_limit": 1.25,
                 "wake_length": 3},
        "flow": )",
                        flow, "}");
  };
  auto rans = ResolveCase(
      Parse(body(R"({"mach": 2, "model": "RANS_SA", "reynolds": 1e6})")),
      NoGrid());
  ASSERT_TRUE(rans.ok()) << rans.status();
  ASSERT_EQ(rans->plan.warnings.size(), 1u);
  EXPECT_THAT(rans->plan.warnings[0],
              HasSubstr("flow.sa_compressibility_correction raises it"));
  auto corrected =
      ResolveCase(Parse(body(R"({"mach": 2, "model": "RANS_SA", "reynolds": 1e6,
                     "sa_compressibility_correction": true})")),
                  NoGrid());
  ASSERT_TRUE(corrected.ok()) << corrected.status();
  ASSERT_EQ(corrected->plan.warnings.size(), 1u);
  EXPECT_THAT(corrected->plan.warnings[0],
              HasSubstr("has been checked at Mach 2 only"));
  // The correlations it was checked against come with the case.
  ASSERT_EQ(corrected->base_pressure_estimates.size(), 2u);
  EXPECT_EQ(corrected->base_pressure_estimates[0].correlation, "mccoy_1981");
  EXPECT_NEAR(corrected->base_pressure_estimates[0].pressure_ratio, 0.5289,
              1e-3);
  auto laminar = ResolveCase(
      Parse(body(R"({"mach": 2, "model": "LAMINAR", "reynolds": 1e6})")),
      NoGrid());
  ASSERT_TRUE(laminar.ok()) << laminar.status();
  EXPECT_TRUE(laminar->plan.warnings.empty());
}

TEST(ResolvedCaseTest, TargetYPlusSetsTheWallSpacing) {
  const std::string section = R"("geometry": {"section": {"shape": "DIAMOND",
      "thickness_ratio": 0.03, "chord": 1}},
      "grid": {"axial": 32, "normal": 48, )";
  auto set =
      ResolveCase(Parse(absl::StrCat("{", section, R"("target_y_plus": 1},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e6}})")),
                  NoGrid());
  ASSERT_TRUE(set.ok()) << set.status();
  EXPECT_NEAR(set->spec.grid().wall_spacing(), 5.488e-5, 1e-8);
  EXPECT_TRUE(set->plan.warnings.empty());

  auto euler =
      ResolveCase(Parse(absl::StrCat("{", section, R"("target_y_plus": 1},
          "flow": {"mach": 2}})")),
                  NoGrid());
  ASSERT_FALSE(euler.ok());
  EXPECT_THAT(euler.status().message(),
              HasSubstr("grid.target_y_plus = 1: applies to viscous models"));

  auto both = ResolveCase(
      Parse(absl::StrCat("{", section,
                         R"("target_y_plus": 1, "wall_spacing": 1e-4},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e6}})")),
      NoGrid());
  ASSERT_FALSE(both.ok());
  EXPECT_THAT(both.status().message(),
              HasSubstr("give grid.wall_spacing or grid.target_y_plus, not "
                        "both"));

  auto high =
      ResolveCase(Parse(absl::StrCat("{", section, R"("target_y_plus": 50},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e6}})")),
                  NoGrid());
  ASSERT_FALSE(high.ok());
  EXPECT_THAT(high.status().message(), HasSubstr("grid.target_y_plus = 50"));

  // 1e-3 at Re = 1e6: y+ = 18.2, a warning; 0.01: 182, refused.
  auto coarse =
      ResolveCase(Parse(absl::StrCat("{", section, R"("wall_spacing": 1e-3},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e6}})")),
                  NoGrid());
  ASSERT_TRUE(coarse.ok()) << coarse.status();
  ASSERT_EQ(coarse->plan.warnings.size(), 1u);
  EXPECT_THAT(coarse->plan.warnings[0],
              HasSubstr("estimated first-cell y+ of 18.2"));
  auto refused =
      ResolveCase(Parse(absl::StrCat("{", section, R"("wall_spacing": 1e-2},
          "flow": {"mach": 2, "model": "LAMINAR", "reynolds": 1e6}})")),
                  NoGrid());
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.status().message(),
              HasSubstr("grid.wall_spacing = 0.01: gives an estimated "
                        "first-cell y+ of 182"));
  EXPECT_THAT(refused.status().message(), HasSubstr("y+ <= 30"));
}

}  // namespace
}  // namespace dynderiv::spec

namespace dynderiv::spec {
namespace {

const char kFinner[] = R"({"name": "finner",
    "geometry": {"finned_body": {
      "cone_cylinder": {"diameter": 1, "nose_length_calibers": 2.84,
                        "total_length_calibers": 10},
      "fins": {"count": 4, "root_chord": 1, "span": 1}}},
    "grid": {"axial": 48, "circumferential": 16, "normal": 40,
             "half_body": true, "wall_spacing": 0.004, "growth_limit": 1.2},
    "flow": {"mach": 2.375}, "reference": {"moment_center": {"x": 5.5}}})";

TEST(FinnedBodyCaseTest, ResolvesWithItsFinsAndTheirEstimate) {
  auto r = ResolveCase(Parse(kFinner), ResolveOptions());
  ASSERT_TRUE(r.ok()) << r.status();
  // One cut (the fin at 90°; those at 0 and 180° lie on the symmetry
  // planes): two blocks.
  EXPECT_EQ(r->flow.grid.grid.blocks.size(), 2u);
  EXPECT_THAT(r->flow.grid.description, HasSubstr("with 4 + fins"));
  ASSERT_EQ(r->estimates.size(), 1u);
  EXPECT_EQ(r->estimates[0].theory, "slender_body_fins");
}

TEST(FinnedBodyCaseTest, ALeftOutRollIsPlus) {
  v1::CaseSpec plus = Parse(kFinner);
  plus.mutable_geometry()->mutable_finned_body()->mutable_fins()->set_roll(
      v1::Fins::PLUS);
  auto left_out = ResolveCase(Parse(kFinner), NoGrid());
  auto given = ResolveCase(plus, NoGrid());
  ASSERT_TRUE(left_out.ok() && given.ok());
  EXPECT_EQ(left_out->fingerprint, given->fingerprint);
}

// A left-out tip chord is the root chord: the same fin, the same case; a
// tapered one is another.
TEST(FinnedBodyCaseTest, ALeftOutTipChordIsTheRootChord) {
  v1::CaseSpec stated = Parse(kFinner);
  v1::Fins& fins =
      *stated.mutable_geometry()->mutable_finned_body()->mutable_fins();
  fins.set_tip_chord(fins.root_chord());
  v1::CaseSpec tapered = stated;
  tapered.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_tip_chord(0.5);
  auto left_out = ResolveCase(Parse(kFinner), NoGrid());
  auto given = ResolveCase(stated, NoGrid());
  auto other = ResolveCase(tapered, NoGrid());
  ASSERT_TRUE(left_out.ok() && given.ok() && other.ok());
  EXPECT_EQ(left_out->fingerprint, given->fingerprint);
  EXPECT_NE(left_out->fingerprint, other->fingerprint);
  EXPECT_EQ(left_out->spec.geometry().finned_body().fins().tip_chord(), 1.0);
}

TEST(FinnedBodyCaseTest, BadFinsAreNamedTogether) {
  v1::CaseSpec spec = Parse(kFinner);
  v1::Fins& fins =
      *spec.mutable_geometry()->mutable_finned_body()->mutable_fins();
  fins.set_count(5);
  fins.set_span(0);
  fins.set_trailing_edge_x(10.5);
  fins.set_leading_edge_sweep_deg(85);
  fins.set_tip_chord(-0.5);
  fins.set_thickness(0.08);
  auto r = ResolveCase(spec, NoGrid());
  ASSERT_FALSE(r.ok());
  std::set<std::string> paths;
  for (const auto& x : FieldViolationsOf(r.status())) paths.insert(x.path);
  const std::string f = "geometry.finned_body.fins.";
  EXPECT_EQ(paths, (std::set<std::string>{
                       f + "count", f + "span", f + "trailing_edge_x",
                       f + "leading_edge_sweep_deg", f + "tip_chord",
                       f + "leading_edge_bevel_deg"}));
  EXPECT_THAT(r.status().message(),
              HasSubstr("leading_edge_bevel_deg = 0: must be in (0, 45)"));
  EXPECT_THAT(r.status().message(), HasSubstr("must be 3, 4, 6 or 8"));
  EXPECT_THAT(r.status().message(), HasSubstr("behind the base"));
  EXPECT_THAT(r.status().message(),
              HasSubstr("leading_edge_sweep_deg = 85: must be in [0, 80)"));
  EXPECT_THAT(r.status().message(), HasSubstr("tip_chord = -0.5: must be > 0"));
  // A negative thickness, and a bevel on zero-thickness plates.
  spec = Parse(kFinner);
  spec.mutable_geometry()->mutable_finned_body()->mutable_fins()->set_thickness(
      -0.1);
  EXPECT_THAT(ResolveCase(spec, NoGrid()).status().message(),
              HasSubstr("fins.thickness = -0.1: must be in [0, 1)"));
  spec = Parse(kFinner);
  spec.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_leading_edge_bevel_deg(10);
  EXPECT_THAT(ResolveCase(spec, NoGrid()).status().message(),
              HasSubstr("leading_edge_bevel_deg = 10: is for fins with "
                        "thickness > 0"));
  // Thick fins resolve, as another case than the plates.
  spec = Parse(kFinner);
  v1::CaseSpec thick = spec;
  thick.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_thickness(0.08);
  thick.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_leading_edge_bevel_deg(10);
  auto plates = ResolveCase(spec, NoGrid());
  auto thick_fins = ResolveCase(thick, NoGrid());
  ASSERT_TRUE(plates.ok() && thick_fins.ok()) << thick_fins.status();
  EXPECT_NE(plates->fingerprint, thick_fins->fingerprint);
  // The leading edge ahead of the nose.
  spec = Parse(kFinner);
  spec.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_root_chord(12);
  EXPECT_THAT(ResolveCase(spec, NoGrid()).status().message(),
              HasSubstr("ahead of the nose"));
  // A finned body without its body.
  spec = Parse(kFinner);
  spec.mutable_geometry()->mutable_finned_body()->clear_body();
  EXPECT_THAT(ResolveCase(spec, NoGrid()).status().message(),
              HasSubstr("geometry.finned_body"));
}

TEST(FinnedBodyCaseTest, GridRefusalsNameTheirFields) {
  v1::CaseSpec spec = Parse(kFinner);
  spec.mutable_grid()->set_circumferential(18);
  EXPECT_THAT(ResolveCase(spec, ResolveOptions()).status().message(),
              HasSubstr("grid.circumferential = 18"));
  spec = Parse(kFinner);
  // The root on the cone.
  spec.mutable_geometry()
      ->mutable_finned_body()
      ->mutable_fins()
      ->set_root_chord(8);
  EXPECT_THAT(ResolveCase(spec, ResolveOptions()).status().message(),
              HasSubstr("cylindrical part"));
}

}  // namespace
}  // namespace dynderiv::spec
