#include "solver/ident/forced_identification.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/strings/str_format.h"
#include "solver/ident/forced_methods.h"
#include "solver/ident/method_selection.h"

namespace dynderiv::ident {
namespace {

constexpr double kSpreadWarning = 0.02;

// Names of the in-phase and out-of-phase derivatives of `response`; the
// in-phase one is empty for flap, whose α is constant.
std::pair<std::string, std::string> DerivativeNames(
    ForcedMotion motion, const std::string& response) {
  switch (motion) {
    case ForcedMotion::kPitch:
      return {response + "_alpha", response + "_q_plus_alphadot"};
    case ForcedMotion::kPlunge:
      return {response + "_alpha", response + "_alphadot"};
    case ForcedMotion::kFlap:
      return {"", response + "_q"};
  }
  return {};
}

}  // namespace

absl::StatusOr<IdentificationResult> IdentifyForced(
    const TimeHistory& history, const ForcedOptions& options) {
  absl::StatusOr<std::vector<const ForcedMethod*>> methods = SelectMethods(
      ForcedMethods(), options.methods, ForcedMotionName(options.motion));
  if (!methods.ok()) return methods.status();
  absl::StatusOr<ForcedProblem> problem =
      PrepareForcedProblem(history, options);
  if (!problem.ok()) return problem.status();

  IdentificationResult result;
  result.frequency = problem->omega;
  result.cycles_used = problem->cycles;
  result.window_start = problem->window_start;
  result.window_end = problem->window_end;
  result.amplitude_deg =
      std::abs(problem->x_amplitude) * 180.0 / std::numbers::pi;
  result.mean_deg = problem->x_mean * 180.0 / std::numbers::pi;
  result.warnings = problem->warnings;

  for (const auto& [response, ratio] : problem->harmonic_ratio) {
    result.harmonic_ratio = std::max(result.harmonic_ratio, ratio);
    if (ratio > options.harmonic_warning_ratio) {
      result.warnings.push_back(absl::StrFormat(
          "%s: 2nd and 3rd harmonics are %.1f%% of the fundamental (limit "
          "%.1f%%): the response is not linear in the motion; a smaller "
          "amplitude may be needed",
          response, 100 * ratio, 100 * options.harmonic_warning_ratio));
    }
  }

  for (const ForcedMethod* method : *methods) {
    for (const auto& [response, values] : problem->responses) {
      absl::StatusOr<ForcedEstimate> e = method->fn(*problem, response);
      if (!e.ok()) {
        return absl::Status(e.status().code(),
                            absl::StrCat(method->key, " (", response,
                                         "): ", e.status().message()));
      }
      const auto [static_name, rate_name] =
          DerivativeNames(options.motion, response);
      if (!static_name.empty()) {
        result.derivatives.push_back({static_name, std::string(method->key),
                                      e->static_value, e->static_se,
                                      Normalization::kLOverV, false});
        result.cycle_spread = std::max(result.cycle_spread, e->static_spread);
      }
      result.derivatives.push_back({rate_name, std::string(method->key),
                                    e->rate_value, e->rate_se,
                                    Normalization::kLOverV, true});
      result.cycle_spread = std::max(result.cycle_spread, e->rate_spread);
      result.warnings.insert(result.warnings.end(), e->warnings.begin(),
                             e->warnings.end());
    }
  }
  if (result.cycle_spread > kSpreadWarning) {
    result.warnings.push_back(absl::StrFormat(
        "derivatives vary by %.1f%% from cycle to cycle over the %d cycles "
        "used: the response is not yet periodic or is noisy",
        100 * result.cycle_spread, result.cycles_used));
  }
  return result;
}

}  // namespace dynderiv::ident
