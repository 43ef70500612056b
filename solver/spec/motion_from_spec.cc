#include "solver/spec/motion_from_spec.h"

#include <numbers>
#include <string>

#include "absl/strings/str_cat.h"
#include "solver/spec/field_checks.h"

namespace dynderiv::spec {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

absl::StatusOr<motion::HarmonicParams> Harmonics(const v1::HarmonicMotion& m,
                                                 const char* kind) {
  const std::string at = absl::StrCat("motion.", kind, ".");
  FieldViolationList violations;
  CheckRange(violations, at + "mean_deg", m.mean_deg(), Closed(-30, 30));
  CheckRange(violations, at + "amplitude_deg", m.amplitude_deg(),
             OpenClosed(0, 20));
  CheckRange(violations, at + "reduced_frequency", m.reduced_frequency(),
             OpenClosed(0, 5));
  CheckRange(violations, at + "ramp_fraction", m.ramp_fraction(), Closed(0, 1));
  if (!violations.empty()) return violations.ToStatus();
  motion::HarmonicParams p;
  p.mean = m.mean_deg() * kDegToRad;
  p.amplitude = m.amplitude_deg() * kDegToRad;
  p.reduced_frequency = m.reduced_frequency();
  p.ramp_fraction = m.ramp_fraction();
  return p;
}

}  // namespace

absl::StatusOr<std::unique_ptr<motion::PrescribedMotion>> MotionFromSpec(
    const v1::MotionSpec& spec, double alpha_deg) {
  switch (spec.kind_case()) {
    case v1::MotionSpec::kSteady:
    case v1::MotionSpec::KIND_NOT_SET:
      // No motion at all is a steady case.
      return motion::MakeSteady(alpha_deg * kDegToRad);
    case v1::MotionSpec::kPitch:
    case v1::MotionSpec::kPlunge:
    case v1::MotionSpec::kFlap: {
      const bool pitch = spec.kind_case() == v1::MotionSpec::kPitch;
      const bool plunge = spec.kind_case() == v1::MotionSpec::kPlunge;
      const char* kind = pitch ? "pitch" : plunge ? "plunge" : "flap";
      auto p = Harmonics(pitch    ? spec.pitch()
                         : plunge ? spec.plunge()
                                  : spec.flap(),
                         kind);
      if (!p.ok()) return p.status();
      if (pitch) return motion::MakePitch(*p);
      if (plunge) return motion::MakePlunge(*p);
      return motion::MakeFlap(*p);
    }
    case v1::MotionSpec::kRotary: {
      const double q = spec.rotary().pitch_rate();
      FieldViolationList violations;
      if (!CheckRange(violations, "motion.rotary.pitch_rate", q,
                      OpenClosed(0, 0.1))) {
        return violations.ToStatus();
      }
      return motion::MakeRotary(alpha_deg * kDegToRad, q);
    }
    case v1::MotionSpec::kFree:
      break;
  }
  return InvalidField("motion.free", "",
                      "is a free vibration coupled to the flow, not a "
                      "prescribed motion");
}

}  // namespace dynderiv::spec
