#include "solver/ident/forced_problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/string_view.h"
#include "solver/ident/frequency_estimate.h"
#include "solver/ident/harmonic_fit.h"
#include "solver/status/status_macros.h"

namespace dynderiv::ident {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr size_t kMinSamplesPerCycle = 8;
constexpr int kNoiseHarmonics = 3;

// The column holding the motion variable, or "" when the history has none.
absl::string_view MotionColumn(ForcedMotion motion, const TimeHistory& h) {
  switch (motion) {
    case ForcedMotion::kPitch:
      if (h.Has(kAlphaDeg)) return kAlphaDeg;
      return h.Has(kThetaDeg) ? kThetaDeg : "";
    case ForcedMotion::kPlunge:
      return h.Has(kAlphaDeg) ? kAlphaDeg : "";
    case ForcedMotion::kFlap:
      return h.Has(kThetaDeg) ? kThetaDeg : "";
  }
  return "";
}

absl::Status CheckOptions(const ForcedOptions& o) {
  auto positive = [](const std::optional<double>& v, absl::string_view flag,
                     double max) -> absl::Status {
    if (v && !(std::isfinite(*v) && *v > 0.0 && *v <= max)) {
      return absl::InvalidArgumentError(
          absl::StrCat(flag, " must be in (0, ", max, "] (got ", *v, ")"));
    }
    return absl::OkStatus();
  };
  RETURN_IF_ERROR(positive(o.reduced_frequency, "reduced frequency k", 100.0));
  RETURN_IF_ERROR(positive(o.amplitude_deg, "amplitude_deg", 90.0));
  if (o.mean_deg &&
      !(std::isfinite(*o.mean_deg) && std::abs(*o.mean_deg) <= 90)) {
    return absl::InvalidArgumentError(
        absl::StrCat("mean_deg must be in [-90, 90] (got ", *o.mean_deg, ")"));
  }
  if (o.min_cycles < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("min_cycles must be >= 1 (got ", o.min_cycles, ")"));
  }
  if (!(o.periodicity_tolerance > 0.0 && o.periodicity_tolerance <= 0.5)) {
    return absl::InvalidArgumentError(
        absl::StrCat("periodicity_tolerance must be in (0, 0.5] (got ",
                     o.periodicity_tolerance, ")"));
  }
  if (!(o.harmonic_warning_ratio > 0.0 && o.harmonic_warning_ratio <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("harmonic_warning_ratio must be in (0, 1] (got ",
                     o.harmonic_warning_ratio, ")"));
  }
  return absl::OkStatus();
}

// Index range [begin, end) of the samples with a - eps <= t <= b + eps.
std::pair<size_t, size_t> SamplesWithin(const std::vector<double>& t, double a,
                                        double b, double eps) {
  const auto lo = std::lower_bound(t.begin(), t.end(), a - eps);
  const auto hi = std::upper_bound(t.begin(), t.end(), b + eps);
  return {static_cast<size_t>(lo - t.begin()),
          static_cast<size_t>(hi - t.begin())};
}

// Mean, fundamental and noise level of one channel over one cycle.
struct CycleSignature {
  double mean = 0.0;
  std::complex<double> fundamental;
  double noise_variance_of_mean = 0.0;  // σ²/n
};

absl::StatusOr<CycleSignature> Signature(const std::vector<double>& t,
                                         const std::vector<double>& y,
                                         double omega, double a, double b,
                                         double eps) {
  const auto [begin, end] = SamplesWithin(t, a, b, eps);
  const size_t n = end - begin;
  if (n < kMinSamplesPerCycle) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "only %d samples in the cycle t=[%.6g, %.6g]; at least %d per cycle "
        "are needed",
        n, a, b, kMinSamplesPerCycle));
  }
  const std::span<const double> ts(t.data() + begin, n);
  const std::span<const double> ys(y.data() + begin, n);
  absl::StatusOr<HarmonicFit> fit =
      FitHarmonics(ts, ys, omega, kNoiseHarmonics);
  if (!fit.ok()) return fit.status();
  CycleSignature s;
  s.mean = fit->mean;
  s.fundamental = fit->amplitude[0];
  s.noise_variance_of_mean =
      fit->fit.sigma * fit->fit.sigma / static_cast<double>(n);
  return s;
}

// Number of whole cycles, counted back from the end of the record, over which
// every channel repeats the last cycle's mean and fundamental within the
// tolerance (or within the noise).
absl::StatusOr<int> PeriodicCycles(
    const std::vector<double>& t,
    const std::vector<std::pair<std::string, const std::vector<double>*>>&
        channels,
    double omega, int available, double tolerance) {
  const double period = 2.0 * std::numbers::pi / omega;
  const double end = t.back();
  const double eps = 1e-9 * period;
  int periodic = available;
  for (const auto& [name, values] : channels) {
    absl::StatusOr<CycleSignature> last =
        Signature(t, *values, omega, end - period, end, eps);
    if (!last.ok()) return last.status();
    const double scale = std::abs(last->fundamental);
    if (!(scale > 0.0)) continue;
    for (int j = 1; j < periodic; ++j) {
      absl::StatusOr<CycleSignature> cycle = Signature(
          t, *values, omega, end - (j + 1) * period, end - j * period, eps);
      if (!cycle.ok()) return cycle.status();
      const double deviation =
          std::max(std::abs(cycle->mean - last->mean),
                   std::abs(cycle->fundamental - last->fundamental)) /
          scale;
      const double noise = 4.0 *
                           std::sqrt(2.0 * (cycle->noise_variance_of_mean +
                                            last->noise_variance_of_mean)) /
                           scale;
      if (deviation > std::max(tolerance, noise)) {
        periodic = j;
        break;
      }
    }
  }
  return periodic;
}

}  // namespace

absl::string_view ForcedMotionName(ForcedMotion motion) {
  switch (motion) {
    case ForcedMotion::kPitch:
      return "pitch";
    case ForcedMotion::kPlunge:
      return "plunge";
    case ForcedMotion::kFlap:
      return "flap";
  }
  return "?";
}

absl::StatusOr<ForcedProblem> PrepareForcedProblem(
    const TimeHistory& history, const ForcedOptions& options) {
  if (absl::Status s = CheckOptions(options); !s.ok()) return s;
  if (absl::Status s = history.Validate(2 * kMinSamplesPerCycle); !s.ok()) {
    return s;
  }
  const absl::string_view motion_name = ForcedMotionName(options.motion);
  ForcedProblem p;
  p.motion = options.motion;

  std::vector<std::pair<std::string, const std::vector<double>*>> responses;
  for (absl::string_view name : {kPitchMoment, kNormalForce}) {
    if (!history.Has(name)) continue;
    if (absl::Status s = RequireVarying(history.Channel(name), name); !s.ok()) {
      return s;
    }
    responses.emplace_back(std::string(name), &history.Channel(name));
  }
  if (responses.empty()) {
    return absl::InvalidArgumentError(
        "history has neither a 'Cm' nor a 'CN' column: nothing to identify");
  }

  const std::vector<double>& t = history.time();
  const absl::string_view motion_column = MotionColumn(options.motion, history);
  std::vector<double> x_rad;
  if (!motion_column.empty()) {
    const std::vector<double>& x_deg = history.Channel(motion_column);
    const auto [lo, hi] = std::minmax_element(x_deg.begin(), x_deg.end());
    if (*hi - *lo <= 1e-12 * std::max(1.0, std::abs(*hi))) {
      return absl::InvalidArgumentError(absl::StrCat(
          "motion column '", motion_column, "' is constant (", *lo,
          " deg): the motion amplitude is zero, so no derivative can be "
          "identified"));
    }
    x_rad.reserve(x_deg.size());
    for (double v : x_deg) x_rad.push_back(v * kDegToRad);
  } else if (!options.reduced_frequency || !options.amplitude_deg) {
    return absl::InvalidArgumentError(absl::StrCat(
        motion_name, " identification needs the motion: a column '",
        options.motion == ForcedMotion::kFlap ? kThetaDeg : kAlphaDeg,
        "' in the history, or both the reduced frequency (--k) and the "
        "amplitude (--amplitude-deg)"));
  }

  // Frequency.
  if (options.reduced_frequency) {
    p.omega = *options.reduced_frequency;
  } else {
    absl::StatusOr<double> omega = EstimateFrequency(t, x_rad, motion_column);
    if (!omega.ok()) return omega.status();
    p.omega = *omega;
  }
  p.period = 2.0 * std::numbers::pi / p.omega;
  const double span = t.back() - t.front();
  const double eps = 1e-9 * p.period;
  const int available = static_cast<int>(std::floor(span / p.period + 1e-9));
  if (available < options.min_cycles) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "history spans %.3g forcing cycles (t from %.6g to %.6g, period "
        "%.6g); at least %d whole cycle%s needed",
        span / p.period, t.front(), t.back(), p.period, options.min_cycles,
        options.min_cycles == 1 ? " is" : "s are"));
  }

  // Periodic window.
  int cycles = available;
  if (options.transient_cycles >= 0) {
    cycles = available - options.transient_cycles;
    if (cycles < options.min_cycles) {
      return absl::InvalidArgumentError(
          absl::StrCat("after discarding ", options.transient_cycles,
                       " transient cycles only ", std::max(cycles, 0), " of ",
                       available, " whole cycles remain; at least ",
                       options.min_cycles, " are needed"));
    }
  } else {
    std::vector<std::pair<std::string, const std::vector<double>*>> checked =
        responses;
    if (!x_rad.empty())
      checked.emplace_back(std::string(motion_column), &x_rad);
    absl::StatusOr<int> periodic = PeriodicCycles(
        t, checked, p.omega, available, options.periodicity_tolerance);
    if (!periodic.ok()) return periodic.status();
    cycles = *periodic;
    if (cycles < options.min_cycles) {
      return absl::InvalidArgumentError(absl::StrCat(
          "only ", cycles, " periodic cycles at the end of the record (of ",
          available, "); at least ", options.min_cycles,
          " are needed: the response has not settled"));
    }
  }
  p.cycles = cycles;
  p.window_end = t.back();
  p.window_start = p.window_end - cycles * p.period;

  // Samples touching the window.
  const auto [inside_begin, inside_end] =
      SamplesWithin(t, p.window_start, p.window_end, eps);
  const size_t begin = inside_begin > 0 ? inside_begin - 1 : 0;
  const size_t end = std::min(t.size(), inside_end + 1);
  p.t.assign(t.begin() + begin, t.begin() + end);
  p.inside_begin = inside_begin - begin;
  p.inside_end = inside_end - begin;
  // Snap the window to the data where it starts within round-off of t_0.
  p.window_start = std::max(p.window_start, p.t.front());

  // Motion model.
  const std::vector<double> t_inside = p.Inside(p.t);
  if (!x_rad.empty()) {
    const std::vector<double> x_window(x_rad.begin() + begin,
                                       x_rad.begin() + end);
    absl::StatusOr<HarmonicFit> fit =
        FitHarmonics(t_inside, p.Inside(x_window), p.omega, 1);
    if (!fit.ok()) return fit.status();
    p.x_mean = fit->mean;
    p.x_amplitude = fit->amplitude[0];
    const double measured_deg = std::abs(p.x_amplitude) / kDegToRad;
    if (options.amplitude_deg) {
      const double mismatch = std::abs(measured_deg - *options.amplitude_deg) /
                              *options.amplitude_deg;
      if (mismatch > 0.01) {
        p.warnings.push_back(absl::StrFormat(
            "the given amplitude %.6g deg differs from the %.6g deg measured "
            "in '%s' by %.1f%%; using the given one",
            *options.amplitude_deg, measured_deg, motion_column,
            100 * mismatch));
      }
      p.x_amplitude *= *options.amplitude_deg / measured_deg;
    }
    if (options.mean_deg) p.x_mean = *options.mean_deg * kDegToRad;
    p.dx_measured.reserve(p.t.size());
    for (size_t i = begin; i < end; ++i) {
      p.dx_measured.push_back(x_rad[i] - p.x_mean);
    }
  } else {
    p.x_mean = options.mean_deg.value_or(0.0) * kDegToRad;
    // x0 + A·sin(ωt) = x0 + Re(−iA·e^{iωt}).
    p.x_amplitude = {0.0, -*options.amplitude_deg * kDegToRad};
  }
  for (double ti : p.t) {
    const std::complex<double> phasor =
        p.x_amplitude * std::polar(1.0, p.omega * ti);
    p.dx_model.push_back(std::real(phasor));
    p.rate_model.push_back(-p.omega * std::imag(phasor));
  }
  if (p.dx_measured.empty()) p.dx_measured = p.dx_model;
  const bool rotates = options.motion != ForcedMotion::kPlunge;
  if (rotates && history.Has(kPitchRate)) {
    const std::vector<double>& q = history.Channel(kPitchRate);
    p.rate_measured.assign(q.begin() + begin, q.begin() + end);
  } else {
    p.rate_measured = p.rate_model;
  }

  // Responses, their noise and their harmonic content.
  for (const auto& [name, values] : responses) {
    std::vector<double> y(values->begin() + begin, values->begin() + end);
    absl::StatusOr<HarmonicFit> fit =
        FitHarmonics(t_inside, p.Inside(y), p.omega, kNoiseHarmonics);
    if (!fit.ok()) return fit.status();
    p.noise_sigma[name] = fit->fit.sigma;
    const double fundamental = fit->Magnitude(1);
    p.harmonic_ratio[name] =
        fundamental > 0.0
            ? std::hypot(fit->Magnitude(2), fit->Magnitude(3)) / fundamental
            : 0.0;
    p.responses.emplace(name, std::move(y));
  }
  return p;
}

}  // namespace dynderiv::ident
