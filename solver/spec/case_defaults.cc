#include "solver/spec/case_defaults.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "solver/spec/grid_from_spec.h"
#include "solver/theory/flat_plate_friction.h"

namespace dynderiv::spec {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using S = DefaultScope;

bool Generated(const v1::CaseSpec& s) { return !LoadsGrid(s.grid()); }

bool HarmonicBalance(const v1::CaseSpec& s) {
  return s.numerics().time_method() == "harmonic_balance";
}

bool Applies(DefaultScope scope, const v1::CaseSpec& s) {
  const bool section = s.geometry().has_section();
  const bool plate = s.geometry().has_flat_plate();
  const v1::MotionSpec& m = s.motion();
  switch (scope) {
    case S::kAlways:
      return true;
    case S::kGeneratedBody:
      return Generated(s) && !section && !plate;
    case S::kGeneratedSection:
      return Generated(s) && section;
    case S::kViscousSection:
      return Applies(S::kGeneratedSection, s) && Applies(S::kViscous, s);
    case S::kGeneratedPlate:
      return Generated(s) && plate;
    case S::kTargetYPlus:
      return Generated(s) && s.grid().target_y_plus() > 0.0 &&
             (s.flow().model() == v1::FlowSpec::LAMINAR ||
              s.flow().model() == v1::FlowSpec::RANS_SA);
    case S::kHalfBody:
      return Generated(s) && !section && !plate && s.grid().half_body();
    case S::kFullBody:
      return Generated(s) && !section && !plate && !s.grid().half_body();
    case S::kNnd:
      return s.numerics().scheme() == "nnd";
    case S::kRoe:
      return s.numerics().scheme() == "roe";
    case S::kHarmonic:
      return m.has_pitch() || m.has_plunge() || m.has_flap();
    case S::kDualTimeHarmonic:
      return Applies(S::kHarmonic, s) && !HarmonicBalance(s);
    case S::kHarmonicBalance:
      return Applies(S::kHarmonic, s) && HarmonicBalance(s);
    case S::kFree:
      return m.has_free();
    case S::kViscous:
      return s.flow().model() == v1::FlowSpec::LAMINAR ||
             s.flow().model() == v1::FlowSpec::RANS_SA;
    case S::kLineImplicit:
      // An unknown key too: its error should stand alone, not bring a
      // missing CFL with it.
      return s.numerics().inner_solver() != "lu_sgs";
    case S::kLuSgs:
      return s.numerics().inner_solver() == "lu_sgs";
    case S::kNewtonKrylov:
      return s.numerics().inner_solver() == "newton_krylov";
    case S::kRansNewtonKrylov:
      return s.numerics().inner_solver() == "newton_krylov" &&
             s.flow().model() == v1::FlowSpec::RANS_SA;
    case S::kFinnedBody:
      // Not kAlways: the path would create an empty geometry message on a
      // loaded grid's case.
      return s.geometry().has_finned_body();
  }
  return false;
}

// The leaf field of `path` and its parent message, creating parents on the
// way except members of a oneof (motion.rotary exists only in a rotary
// case). Null when a parent is an unset oneof member.
Message* ParentOf(Message* root, absl::string_view path,
                  const FieldDescriptor** leaf) {
  std::vector<absl::string_view> parts = absl::StrSplit(path, '.');
  Message* m = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const FieldDescriptor* f =
        m->GetDescriptor()->FindFieldByName(std::string(parts[i]));
    if (f == nullptr) return nullptr;
    const auto* reflection = m->GetReflection();
    if (f->containing_oneof() != nullptr && !reflection->HasField(*m, f)) {
      return nullptr;
    }
    m = reflection->MutableMessage(m, f);
  }
  *leaf = m->GetDescriptor()->FindFieldByName(std::string(parts.back()));
  return *leaf == nullptr ? nullptr : m;
}

// Whether the field at `path` of a case spec is a bool (its row's number
// then reads as true or false).
bool IsBool(absl::string_view path) {
  const google::protobuf::Descriptor* m = v1::CaseSpec::descriptor();
  const FieldDescriptor* f = nullptr;
  for (absl::string_view part : absl::StrSplit(path, '.')) {
    if (m == nullptr) return false;
    f = m->FindFieldByName(std::string(part));
    if (f == nullptr) return false;
    m = f->message_type();
  }
  return f != nullptr && f->cpp_type() == FieldDescriptor::CPPTYPE_BOOL;
}

bool IsLeftOut(const Message& m, const FieldDescriptor* f) {
  const auto* r = m.GetReflection();
  if (f->has_presence()) return !r->HasField(m, f);
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      return r->GetDouble(m, f) == 0.0;
    case FieldDescriptor::CPPTYPE_UINT32:
      return r->GetUInt32(m, f) == 0;
    case FieldDescriptor::CPPTYPE_STRING:
      return r->GetString(m, f).empty();
    case FieldDescriptor::CPPTYPE_ENUM:
      return r->GetEnumValue(m, f) == 0;
    default:
      return false;
  }
}

void Set(Message* m, const FieldDescriptor* f, const FieldDefault& d) {
  const auto* r = m->GetReflection();
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      r->SetDouble(m, f, d.number);
      break;
    case FieldDescriptor::CPPTYPE_UINT32:
      r->SetUInt32(m, f, static_cast<uint32_t>(d.number));
      break;
    case FieldDescriptor::CPPTYPE_STRING:
      r->SetString(m, f, std::string(d.text));
      break;
    case FieldDescriptor::CPPTYPE_ENUM:
      r->SetEnumValue(m, f, static_cast<int>(d.number));
      break;
    case FieldDescriptor::CPPTYPE_BOOL:
      r->SetBool(m, f, d.number != 0.0);
      break;
    default:
      break;
  }
}

// Rows whose value is computed from the spec; the table gives the factor
// or floor and says so in `rule`.
constexpr absl::string_view kMaxCycles = "identification.max_cycles";
constexpr absl::string_view kTimeStep = "numerics.time_step";
constexpr absl::string_view kCheckpointInterval =
    "numerics.checkpoint_interval";
constexpr absl::string_view kWallSpacing = "grid.wall_spacing";
constexpr absl::string_view kTipChord = "geometry.finned_body.fins.tip_chord";

}  // namespace

const std::vector<FieldDefault>& CaseDefaults() {
  static const auto* table = new std::vector<FieldDefault>{
      {"grid.axial", S::kGeneratedBody, 64, "", ""},
      {"grid.axial", S::kGeneratedSection, 128, "", ""},
      {"grid.circumferential", S::kHalfBody, 48, "", ""},
      {"grid.circumferential", S::kFullBody, 96, "", ""},
      {"grid.normal", S::kGeneratedBody, 48, "", ""},
      {"grid.normal", S::kGeneratedSection, 64, "", ""},
      // The algebraic O-grid's cells at a sharp edge (the lines fanned
      // about the edge's bisector) held laminar inner iterations from
      // converging: a 3 % diamond at Mach 2, Re 2e4, pitching, had 78 of
      // 180 steps at the cap (held steady, its line iterations diverged
      // from the trailing-edge wall cell at CFL 5); smoothed, every step
      // converged, in half the time (docs/viscous_flow.md). Euler
      // sections keep their grids.
      {"grid.smoothing_iterations", S::kViscousSection, 50, "", ""},
      {kWallSpacing, S::kTargetYPlus, 1, "",
       "× y⁺/(Re·√(Cf/2)) at y⁺ = grid.target_y_plus (flat-plate Cf)"},
      // The plate: Blasius's layer is 5·x/√Re_x thick; 1e-4 plate lengths
      // puts about 25 cells in it at x = 0.2 L and Re_L = 1e5.
      {"grid.axial", S::kGeneratedPlate, 96, "", ""},
      {"grid.normal", S::kGeneratedPlate, 64, "", ""},
      {"grid.wall_spacing", S::kGeneratedPlate, 1e-4, "", ""},
      {"geometry.flat_plate.upstream_length", S::kGeneratedPlate, 0.5, "", ""},
      {"geometry.flat_plate.height", S::kGeneratedPlate, 1.0, "", ""},
      {"geometry.flat_plate.leading_edge_spacing", S::kGeneratedPlate, 1e-3, "",
       ""},
      {"grid.wall_spacing", S::kAlways, 1e-3, "", ""},
      {"grid.growth_limit", S::kAlways, 1.15, "", ""},
      {"flow.gamma", S::kAlways, 1.4, "", ""},
      {"flow.model", S::kAlways, v1::FlowSpec::EULER, "", ""},
      {"flow.temperature_k", S::kViscous, 288.15, "", ""},
      {"flow.prandtl", S::kViscous, 0.72, "", ""},
      // Small: on the ANSR demo grid the ±q difference quotient is still
      // 8 % (CNq) from its q → 0 limit at q = 0.001 … 26 % at 0.01, while a
      // forced case at k = 0.05, 1° reaches q = 0.0009 (docs/rotary.md).
      {"motion.rotary.pitch_rate", S::kAlways, 0.001, "", ""},
      // Viscous: Roe, whose entropy and shear waves carry no dissipation
      // where the flow is tangent to a face (the fix widens only the
      // acoustic ones there); Steger–Warming's splitting smears boundary
      // layers (van Leer, Thomas & Roe, AIAA 87-1104).
      {"numerics.scheme", S::kViscous, 0, "roe", ""},
      {"numerics.scheme", S::kAlways, 0, "nnd", ""},
      {"numerics.limiter", S::kNnd, 0, "minmod", ""},
      {"numerics.limiter", S::kRoe, 0, "van_albada", ""},
      {"numerics.entropy_fix", S::kRoe, 0.1, "", ""},
      // Roe's flux alone let the blunt cone's bow shock decouple from one
      // meridian to the next (the carbuncle): its RANS free vibration
      // converged 163 of 170 steps, 406 s; with the fix 170 of 170, 129 s,
      // and the derivatives within 0.6 % (docs/viscous_flow.md).
      {"numerics.carbuncle_fix", S::kRoe, 1, "", ""},
      // Line-implicit iterations while they converge well, Newton–Krylov
      // once they stall or would miss the cap: on the ANSR demo all 96 steps
      // converge in 114 s against 95 of 96 in 138 s for line_implicit alone
      // (its steady start too: 30 iterations against 122), and the
      // 172k-cell ANSR grid, where line_implicit stalls below 3 orders,
      // converges (docs/inner_solver.md).
      {"numerics.inner_solver", S::kAlways, 0, "newton_krylov", ""},
      {"numerics.line_sweeps", S::kAlways, 2, "", ""},
      // "planes" carries a boundary layer's streamwise coupling across the
      // grid in a sweep (the flat plates converge faster), but on the
      // sections' O-grids its stronger steps broke down at the trailing-edge
      // seam within 4 inner iterations a step (docs/viscous_flow.md).
      {"numerics.line_order", S::kAlways, 0, "colours", ""},
      {"numerics.operator_refresh", S::kAlways, 10, "", ""},
      // RANS: Newton from the first iteration, its CFL free to grow and 30
      // Krylov vectors. With the Euler defaults the ANSR 5-caliber RANS
      // steady start (41k cells, y⁺ 1) was 5.3 orders down after 300
      // iterations and falling a tenth of an order in 30; with these it
      // converged 8 orders in 70, and the TMR plates 8 orders in 92–139
      // (docs/viscous_flow.md).
      {"numerics.krylov_dimension", S::kRansNewtonKrylov, 30, "", ""},
      {"numerics.cfl_max", S::kRansNewtonKrylov, 1e7, "", ""},
      {"numerics.newton_switch", S::kRansNewtonKrylov, 0, "", ""},
      {"numerics.krylov_dimension", S::kNewtonKrylov, 10, "", ""},
      {"numerics.cfl_growth", S::kNewtonKrylov, 1, "", ""},
      {"numerics.cfl_max", S::kNewtonKrylov, 1000, "", ""},
      // A switch at 0.8 (a tenth of an order an iteration) took the demo's
      // steps to Newton as they neared the target, where a Newton
      // iteration's 3–4 Krylov vectors cost more than the line iterations
      // left: 212 s against 114 s at 0.9. The goal (the rate would miss
      // the cap) catches the slow steps either way (docs/inner_solver.md).
      {"numerics.newton_switch", S::kNewtonKrylov, 0.9, "", ""},
      // The line-implicit solver's pseudo-time term limits its rate: on the
      // 0.5 % biconvex at Mach 3, k = 0.05, every step stopped at the cap
      // with CFL 5 and 179 of 180 converged with 20.
      {"numerics.cfl", S::kLineImplicit, 20, "", ""},
      {"numerics.cfl", S::kLuSgs, 5, "", ""},
      {"numerics.cfl_start", S::kAlways, 1, "", ""},
      {"numerics.cfl_ramp_iterations", S::kAlways, 50, "", ""},
      {"numerics.steps_per_cycle", S::kDualTimeHarmonic, 60, "", ""},
      {"numerics.time_method", S::kAlways, 0, "dual_time", ""},
      // Two harmonics, solved from the one-harmonic solution: the change
      // from one to two is the truncation part of the standard errors
      // (docs/harmonic_balance.md).
      {"numerics.harmonics", S::kHarmonicBalance, 2, "", ""},
      {"numerics.harmonic_diagonal", S::kHarmonicBalance, 1, "", ""},
      {"numerics.harmonic_oversampling", S::kHarmonicBalance, 1, "", ""},
      {kTimeStep, S::kFree, 1e-3, "", "× motion.free.duration"},
      // With the extrapolated start, the cycle-wide reference and the load
      // test, the 0.5 % biconvex at Mach 3, k = 0.05 gives Cm_q + Cm_α̇ and
      // CN_q + CN_α̇ within 0.25 % and 0.43 % of 300 iterations / 6 orders
      // (3 orders: 0.52 % and 1.07 %), 179 of 180 steps converged, 16
      // iterations a step (docs/inner_solver.md).
      {"numerics.max_inner_iterations", S::kAlways, 40, "", ""},
      {"numerics.inner_residual_drop", S::kAlways, 3.5, "", ""},
      {"numerics.inner_load_tolerance", S::kAlways, 1e-3, "", ""},
      {"numerics.step_start", S::kAlways, 0, "extrapolate", ""},
      {"numerics.steady_max_iterations", S::kAlways, 2000, "", ""},
      {"numerics.steady_residual_drop", S::kAlways, 6, "", ""},
      {kCheckpointInterval, S::kDualTimeHarmonic, 1, "",
       "× numerics.steps_per_cycle"},
      {kCheckpointInterval, S::kFree, 100, "", ""},
      {"identification.normalization", S::kAlways, v1::L_OVER_V, "", ""},
      // Left out and PLUS are the same fins, and so the same case.
      {"geometry.finned_body.fins.roll", S::kFinnedBody, v1::Fins::PLUS, "",
       ""},
      // Left out (0) and the root chord are the same rectangular or swept
      // fin, and so the same case.
      {kTipChord, S::kFinnedBody, 1, "", "× fins.root_chord"},
      {"identification.convergence_tolerance", S::kAlways, 0.005, "", ""},
      {"identification.min_cycles", S::kAlways, 2, "", ""},
      {kMaxCycles, S::kAlways, 8, "", "at least identification.min_cycles"},
      {"identification.periodicity_tolerance", S::kAlways, 0.002, "", ""},
      {"identification.harmonic_warning_ratio", S::kAlways, 0.05, "", ""},
  };
  return *table;
}

void ApplyDefaults(v1::CaseSpec* spec) {
  for (const FieldDefault& d : CaseDefaults()) {
    if (!Applies(d.scope, *spec)) continue;
    const FieldDescriptor* leaf = nullptr;
    Message* parent = ParentOf(spec, d.path, &leaf);
    if (parent == nullptr || !IsLeftOut(*parent, leaf)) continue;
    FieldDefault value = d;
    if (d.path == kMaxCycles) {
      value.number =
          std::max<double>(d.number, spec->identification().min_cycles());
    } else if (d.path == kTimeStep) {
      value.number = d.number * spec->motion().free().duration();
      if (value.number == 0.0) continue;  // no duration: the validator says so
    } else if (d.path == kWallSpacing && d.scope == S::kTargetYPlus) {
      const double re = spec->flow().reynolds();
      // No Reynolds number: the validator says so, and names the spacing
      // it could not set.
      if (!(re > 0.0) || !std::isfinite(re)) continue;
      value.number =
          d.number * theory::WallSpacingForYPlus(
                         spec->grid().target_y_plus(), re,
                         spec->flow().model() == v1::FlowSpec::RANS_SA);
    } else if (d.path == kTipChord) {
      value.number =
          d.number * spec->geometry().finned_body().fins().root_chord();
      // No usable root chord: the validator names it, not a tip set from it.
      if (!(value.number > 0.0) || !std::isfinite(value.number)) continue;
    } else if (d.path == kCheckpointInterval &&
               d.scope == S::kDualTimeHarmonic) {
      value.number = d.number * spec->numerics().steps_per_cycle();
    }
    Set(parent, leaf, value);
  }
}

std::string DefaultValueText(const FieldDefault& row) {
  std::string t;
  if (!row.text.empty()) {
    t = absl::StrCat("\"", row.text, "\"");
  } else if (IsBool(row.path)) {
    t = row.number != 0.0 ? "true" : "false";
  } else {
    t = absl::StrFormat("%g", row.number);
  }
  if (!row.rule.empty()) t = absl::StrCat(t, " ", row.rule);
  return t;
}

double DefaultNumber(absl::string_view path) {
  for (const FieldDefault& d : CaseDefaults()) {
    if (d.path == path && d.scope == S::kAlways) return d.number;
  }
  return 0.0;
}

std::string DefaultText(absl::string_view path) {
  std::vector<std::string> texts;
  for (const FieldDefault& d : CaseDefaults()) {
    if (d.path == path) texts.push_back(DefaultValueText(d));
  }
  return absl::StrJoin(texts, " or ");
}

}  // namespace dynderiv::spec
