#ifndef DYNDERIV_SOLVER_IDENT_FORCED_PROBLEM_H_
#define DYNDERIV_SOLVER_IDENT_FORCED_PROBLEM_H_

#include <complex>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "solver/ident/derivative.h"
#include "solver/ident/time_history.h"

namespace dynderiv::ident {

// The forced simple-harmonic motions of DESIGN.md "Motions". The motion
// variable x is α for pitch and plunge and θ for flap; its rate is α̇ = q
// (pitch), α̇ (plunge) or q (flap).
enum class ForcedMotion { kPitch, kPlunge, kFlap };

absl::string_view ForcedMotionName(ForcedMotion motion);

struct ForcedOptions {
  ForcedMotion motion = ForcedMotion::kPitch;
  // Known motion parameters; each one not given is estimated from the
  // motion column.
  std::optional<double> reduced_frequency;  // k = ω·L/V
  std::optional<double> amplitude_deg;
  std::optional<double> mean_deg;
  // Method keys; empty = every forced method.
  std::vector<std::string> methods;
  // Whole cycles to discard at the start; negative = detect automatically.
  int transient_cycles = -1;
  // Whole periodic cycles required.
  int min_cycles = 1;
  // Relative deviation from the last cycle under which a cycle is periodic.
  // REQUIRES: > 0. Like the next one it has no defaults: spec/case_defaults.cc
  // is the one place a case default is written, and spec:: fills every field
  // from the resolved case; other callers (tests, benchmarks) set them.
  double periodicity_tolerance = 0.0;
  // Warn when √(|C2|² + |C3|²) / |C1| of a response exceeds this.
  // REQUIRES: > 0.
  double harmonic_warning_ratio = 0.0;
};

// A forced-motion history cut to whole periodic cycles, with the regressors
// of the linear model  C = C0 + A·Δx + B·(dx/dt*)  sampled at the same
// times as the responses. A is the static derivative (per radian) and B the
// rate derivative (per L/V).
struct ForcedProblem {
  ForcedMotion motion = ForcedMotion::kPitch;
  double omega = 0.0;  // forcing frequency per unit t*
  double period = 0.0;
  // Motion model x(t) = x0 + Re(X·e^{iωt}), radians.
  double x_mean = 0.0;
  std::complex<double> x_amplitude;
  // Analysis window: `cycles` whole periods ending at window_end.
  double window_start = 0.0;
  double window_end = 0.0;
  int cycles = 0;

  // Samples covering the window plus one neighbour at each end (so that
  // interpolating quadratures can reach the window edges). Samples
  // [inside_begin, inside_end) lie within the window.
  std::vector<double> t;
  size_t inside_begin = 0;
  size_t inside_end = 0;
  // Model regressors: Δx and dx/dt* of the fitted (or given) sinusoid.
  std::vector<double> dx_model;
  std::vector<double> rate_model;
  // Measured regressors where the history has them (Δx from the motion
  // column, rate from 'q' for pitch and flap), the model's otherwise.
  std::vector<double> dx_measured;
  std::vector<double> rate_measured;
  // Response channels ("Cm", "CN") on the same samples.
  std::map<std::string, std::vector<double>> responses;
  // Noise standard deviation of each response: residual after removing the
  // mean and the first three harmonics over the window.
  std::map<std::string, double> noise_sigma;
  // √(|C2|² + |C3|²) / |C1| of each response over the window.
  std::map<std::string, double> harmonic_ratio;
  std::vector<std::string> warnings;

  // Helpers that slice the inside samples.
  std::vector<double> Inside(const std::vector<double>& column) const {
    return {column.begin() + inside_begin, column.begin() + inside_end};
  }
};

// Validates the history and options and builds the problem: frequency (given
// or estimated), motion model, transient removal, window of whole cycles.
// Errors name the column, option or value at fault.
absl::StatusOr<ForcedProblem> PrepareForcedProblem(
    const TimeHistory& history, const ForcedOptions& options);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FORCED_PROBLEM_H_
