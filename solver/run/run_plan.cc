#include "solver/run/run_plan.h"

#include <cmath>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "solver/ident/forced_methods.h"
#include "solver/ident/free_methods.h"
#include "solver/ident/method_selection.h"

namespace dynderiv::run {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMinStepsPerCycle = 16;
constexpr int kMaxSteps = 1'000'000;

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(message);
}

// A double that takes `fallback` at 0 and must then lie in (0, hi].
absl::StatusOr<double> DefaultedPositive(const char* field, double value,
                                         double fallback, double hi) {
  if (value == 0.0) return fallback;
  if (!std::isfinite(value) || value < 0.0 || value > hi) {
    return Invalid(
        absl::StrFormat("%s = %g is outside (0, %g] (0 for the default %g)",
                        field, value, hi, fallback));
  }
  return value;
}

absl::Status PlanIdentification(const v1::IdentificationSpec& id,
                                RunPlan& plan) {
  auto tol = DefaultedPositive("identification.convergence_tolerance",
                               id.convergence_tolerance(), 0.005, 0.1);
  if (!tol.ok()) return tol.status();
  plan.convergence_tolerance = *tol;
  auto periodic = DefaultedPositive("identification.periodicity_tolerance",
                                    id.periodicity_tolerance(), 0.002, 0.5);
  if (!periodic.ok()) return periodic.status();
  plan.periodicity_tolerance = *periodic;
  auto harmonic = DefaultedPositive("identification.harmonic_warning_ratio",
                                    id.harmonic_warning_ratio(), 0.05, 1.0);
  if (!harmonic.ok()) return harmonic.status();
  plan.harmonic_warning_ratio = *harmonic;
  plan.min_cycles = id.min_cycles() == 0 ? 2 : int(id.min_cycles());
  if (id.min_cycles() > 1000) {
    return Invalid(
        absl::StrFormat("identification.min_cycles = %d is outside [1, 1000]",
                        id.min_cycles()));
  }
  plan.max_cycles = id.max_cycles() == 0 ? std::max(8, plan.min_cycles)
                                         : int(id.max_cycles());
  if (id.max_cycles() > 1000 || plan.max_cycles < plan.min_cycles) {
    return Invalid(absl::StrFormat(
        "identification.max_cycles = %d must be in [min_cycles = %d, 1000]",
        id.max_cycles(), plan.min_cycles));
  }
  if (id.transient_cycles() >= uint32_t(plan.max_cycles)) {
    return Invalid(absl::StrFormat(
        "identification.transient_cycles = %d leaves no cycle to analyse "
        "within max_cycles = %d",
        id.transient_cycles(), plan.max_cycles));
  }
  plan.transient_cycles =
      id.transient_cycles() == 0 ? -1 : int(id.transient_cycles());
  plan.methods.assign(id.methods().begin(), id.methods().end());
  plan.normalization = NormalizationOf(id);
  return absl::OkStatus();
}

absl::Status PlanHarmonic(const v1::CaseSpec& spec, const v1::HarmonicMotion& h,
                          RunPlan& plan) {
  plan.reduced_frequency = h.reduced_frequency();
  plan.amplitude_deg = h.amplitude_deg();
  plan.mean_deg = h.mean_deg();
  const uint32_t spc = spec.numerics().steps_per_cycle();
  if (spc != 0 && (spc < uint32_t(kMinStepsPerCycle) || spc > 100000)) {
    return Invalid(absl::StrFormat(
        "numerics.steps_per_cycle = %d %s; allowed [%d, 100000] (0 for the "
        "default 60)",
        spc,
        spc < uint32_t(kMinStepsPerCycle)
            ? "resolves fewer than 16 steps per cycle"
            : "is too many",
        kMinStepsPerCycle));
  }
  plan.steps_per_cycle = spc == 0 ? 60 : int(spc);
  plan.time_step = 2.0 * kPi / plan.reduced_frequency / plan.steps_per_cycle;
  if (int64_t{plan.steps_per_cycle} * plan.max_cycles > kMaxSteps) {
    return Invalid(absl::StrFormat(
        "numerics.steps_per_cycle = %d times identification.max_cycles = %d "
        "is more than %d physical steps",
        plan.steps_per_cycle, plan.max_cycles, kMaxSteps));
  }
  plan.max_steps = plan.steps_per_cycle * plan.max_cycles;
  if (spec.numerics().time_step() != 0.0) {
    plan.warnings.push_back(
        "numerics.time_step is ignored by harmonic motions (the step is one "
        "cycle / numerics.steps_per_cycle)");
  }
  return absl::OkStatus();
}

absl::Status PlanFree(const v1::CaseSpec& spec, RunPlan& plan) {
  const v1::FreeMotion& f = spec.motion().free();
  if (!std::isfinite(f.initial_deg()) || std::abs(f.initial_deg()) > 30.0) {
    return Invalid(absl::StrFormat(
        "motion.free.initial_deg = %g is outside [-30, 30]", f.initial_deg()));
  }
  if (!std::isfinite(f.initial_rate()) || std::abs(f.initial_rate()) > 1.0) {
    return Invalid(absl::StrFormat(
        "motion.free.initial_rate = %g is outside [-1, 1] (radians per unit "
        "t*)",
        f.initial_rate()));
  }
  if (f.initial_deg() == 0.0 && f.initial_rate() == 0.0) {
    return Invalid(
        "motion.free: initial_deg and initial_rate are both 0, so the body "
        "is never disturbed; give a release angle or rate");
  }
  if (!std::isfinite(f.inertia()) || f.inertia() <= 0.0 || f.inertia() > 1e9) {
    return Invalid(absl::StrFormat(
        "motion.free.inertia = %g must be > 0 (and <= 1e9)", f.inertia()));
  }
  if (!std::isfinite(f.damping()) || f.damping() < 0.0 || f.damping() > 1e9) {
    return Invalid(absl::StrFormat(
        "motion.free.damping = %g must be >= 0 (and <= 1e9)", f.damping()));
  }
  if (!std::isfinite(f.duration()) || f.duration() <= 0.0 ||
      f.duration() > 1e7) {
    return Invalid(absl::StrFormat(
        "motion.free.duration = %g must be > 0 (and <= 1e7)", f.duration()));
  }
  plan.initial_theta = f.initial_deg() * kPi / 180.0;
  plan.initial_rate = f.initial_rate();
  plan.inertia = f.inertia();
  plan.damping = f.damping();
  plan.duration = f.duration();
  const double dt = spec.numerics().time_step();
  if (dt != 0.0 && (!std::isfinite(dt) || dt <= 0.0)) {
    return Invalid(absl::StrFormat(
        "numerics.time_step = %g must be > 0 (0 for duration / 1000)", dt));
  }
  plan.time_step = dt == 0.0 ? f.duration() / 1000.0 : dt;
  const double steps = std::ceil(f.duration() / plan.time_step - 1e-9);
  if (steps > kMaxSteps) {
    return Invalid(absl::StrFormat(
        "numerics.time_step = %g makes motion.free.duration = %g %g steps; "
        "at most %d are allowed",
        plan.time_step, f.duration(), steps, kMaxSteps));
  }
  if (steps < 16) {
    return Invalid(absl::StrFormat(
        "numerics.time_step = %g resolves motion.free.duration = %g in %g "
        "steps; at least 16 are needed",
        plan.time_step, f.duration(), steps));
  }
  plan.max_steps = static_cast<int>(steps);
  if (spec.numerics().steps_per_cycle() != 0) {
    plan.warnings.push_back(
        "numerics.steps_per_cycle is ignored by free motion (set "
        "numerics.time_step)");
  }
  return absl::OkStatus();
}

}  // namespace

const char* MotionKindName(MotionKind kind) {
  switch (kind) {
    case MotionKind::kSteady:
      return "steady";
    case MotionKind::kRotary:
      return "rotary";
    case MotionKind::kPitch:
      return "pitch";
    case MotionKind::kPlunge:
      return "plunge";
    case MotionKind::kFlap:
      return "flap";
    case MotionKind::kFree:
      return "free";
  }
  return "steady";
}

absl::StatusOr<RunPlan> MakeRunPlan(const v1::CaseSpec& spec) {
  RunPlan plan;
  if (auto s = PlanIdentification(spec.identification(), plan); !s.ok()) {
    return s;
  }
  const v1::MotionSpec& m = spec.motion();
  switch (m.kind_case()) {
    case v1::MotionSpec::KIND_NOT_SET:
    case v1::MotionSpec::kSteady:
      plan.kind = MotionKind::kSteady;
      break;
    case v1::MotionSpec::kRotary:
      plan.kind = MotionKind::kRotary;
      break;
    case v1::MotionSpec::kPitch:
      plan.kind = MotionKind::kPitch;
      break;
    case v1::MotionSpec::kPlunge:
      plan.kind = MotionKind::kPlunge;
      break;
    case v1::MotionSpec::kFlap:
      plan.kind = MotionKind::kFlap;
      break;
    case v1::MotionSpec::kFree:
      plan.kind = MotionKind::kFree;
      break;
  }
  const bool harmonic = plan.kind == MotionKind::kPitch ||
                        plan.kind == MotionKind::kPlunge ||
                        plan.kind == MotionKind::kFlap;
  if (plan.kind == MotionKind::kFree) {
    if (auto s = PlanFree(spec, plan); !s.ok()) return s;
    auto methods =
        ident::SelectMethods(ident::FreeMethods(), plan.methods, "free");
    if (!methods.ok()) {
      return Invalid(
          absl::StrCat("identification.methods: ", methods.status().message()));
    }
  } else {
    // No motion at all is a steady case.
    absl::StatusOr<std::unique_ptr<motion::PrescribedMotion>> motion =
        motion::MakeSteady(spec.flow().alpha_deg() * kPi / 180.0);
    if (m.kind_case() != v1::MotionSpec::KIND_NOT_SET) {
      motion = motion::MotionFromSpec(m, spec.flow().alpha_deg());
    }
    if (!motion.ok()) return motion.status();
    plan.motion = std::move(*motion);
    if (plan.kind == MotionKind::kRotary) {
      plan.pitch_rate = plan.motion->At(0.0).q;
    }
    if (harmonic) {
      const v1::HarmonicMotion& h = plan.kind == MotionKind::kPitch ? m.pitch()
                                    : plan.kind == MotionKind::kPlunge
                                        ? m.plunge()
                                        : m.flap();
      if (auto s = PlanHarmonic(spec, h, plan); !s.ok()) return s;
      auto methods = ident::SelectMethods(ident::ForcedMethods(), plan.methods,
                                          MotionKindName(plan.kind));
      if (!methods.ok()) {
        return Invalid(absl::StrCat("identification.methods: ",
                                    methods.status().message()));
      }
    }
  }
  if ((harmonic || plan.kind == MotionKind::kFree) &&
      spec.flow().alpha_deg() != 0.0) {
    return Invalid(absl::StrFormat(
        "flow.alpha_deg = %g applies to steady and rotary cases; a %s motion "
        "sets its angle with motion.%s.%s",
        spec.flow().alpha_deg(), MotionKindName(plan.kind),
        MotionKindName(plan.kind),
        plan.kind == MotionKind::kFree ? "initial_deg" : "mean_deg"));
  }
  const uint32_t every = spec.numerics().checkpoint_interval();
  plan.checkpoint_interval =
      every != 0 ? int(every) : (harmonic ? plan.steps_per_cycle : 100);
  return plan;
}

ident::Normalization NormalizationOf(const v1::IdentificationSpec& spec) {
  return spec.normalization() == v1::L_OVER_2V ? ident::Normalization::kLOver2V
                                               : ident::Normalization::kLOverV;
}

ident::ForcedOptions ForcedOptionsOf(const RunPlan& plan) {
  ident::ForcedOptions o;
  o.motion = plan.kind == MotionKind::kPlunge ? ident::ForcedMotion::kPlunge
             : plan.kind == MotionKind::kFlap ? ident::ForcedMotion::kFlap
                                              : ident::ForcedMotion::kPitch;
  o.reduced_frequency = plan.reduced_frequency;
  o.amplitude_deg = plan.amplitude_deg;
  o.mean_deg = plan.mean_deg;
  o.methods = plan.methods;
  o.normalization = plan.normalization;
  o.transient_cycles = plan.transient_cycles;
  o.min_cycles = plan.min_cycles;
  o.periodicity_tolerance = plan.periodicity_tolerance;
  o.harmonic_warning_ratio = plan.harmonic_warning_ratio;
  return o;
}

}  // namespace dynderiv::run
