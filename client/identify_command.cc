#include "client/identify_command.h"

#include <ostream>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "client/exit_code.h"
#include "client/option_hints.h"
#include "client/result_json.h"
#include "solver/ident/forced_identification.h"
#include "solver/ident/free_identification.h"
#include "solver/ident/history_csv.h"
#include "solver/spec/run_plan.h"

namespace dynderiv::client {
namespace {

std::vector<std::string> SplitMethods(const std::string& text) {
  std::vector<std::string> out;
  for (absl::string_view part : absl::StrSplit(text, ',', absl::SkipEmpty())) {
    out.emplace_back(part);
  }
  return out;
}

absl::StatusOr<ident::ForcedMotion> ParseForcedMotion(const std::string& m) {
  if (m == "pitch") return ident::ForcedMotion::kPitch;
  if (m == "plunge") return ident::ForcedMotion::kPlunge;
  if (m == "flap") return ident::ForcedMotion::kFlap;
  return absl::InvalidArgumentError(absl::StrCat(
      "--motion '", m, "' is not known; allowed: pitch, plunge, flap, free"));
}

bool Given(const CLI::Option* option) {
  return option != nullptr && option->count() > 0;
}

absl::StatusOr<ident::IdentificationResult> Identify(
    const IdentifyFlags& flags) {
  const std::vector<std::string> methods = SplitMethods(flags.methods);
  if (flags.motion == "free") {
    for (const CLI::Option* o : {flags.k_option, flags.amplitude_option,
                                 flags.mean_option, flags.skip_option}) {
      if (Given(o)) {
        return absl::InvalidArgumentError(absl::StrCat(
            o->get_name(), " applies to forced motions, not to --motion free"));
      }
    }
    if (!Given(flags.inertia_option) || !Given(flags.damping_option)) {
      return absl::InvalidArgumentError(
          "--motion free needs --inertia I* (> 0) and --damping c* (>= 0)");
    }
    absl::StatusOr<ident::TimeHistory> history =
        ident::ReadHistoryCsvFile(flags.history);
    if (!history.ok()) return history.status();
    ident::FreeOptions options;
    options.inertia = flags.inertia;
    options.damping = flags.damping;
    options.methods = methods;
    return ident::IdentifyFree(*history, options);
  }

  absl::StatusOr<ident::ForcedMotion> motion = ParseForcedMotion(flags.motion);
  if (!motion.ok()) return motion.status();
  for (const CLI::Option* o : {flags.inertia_option, flags.damping_option}) {
    if (Given(o)) {
      return absl::InvalidArgumentError(
          absl::StrCat(o->get_name(), " applies to --motion free only"));
    }
  }
  ident::ForcedOptions options = spec::DefaultForcedOptions();
  options.motion = *motion;
  if (Given(flags.k_option)) options.reduced_frequency = flags.k;
  if (Given(flags.amplitude_option))
    options.amplitude_deg = flags.amplitude_deg;
  if (Given(flags.mean_option)) options.mean_deg = flags.mean_deg;
  if (Given(flags.skip_option)) {
    if (flags.skip_cycles < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--skip-cycles must be >= 0 (got ", flags.skip_cycles, ")"));
    }
    options.transient_cycles = flags.skip_cycles;
  }
  options.methods = methods;
  absl::StatusOr<ident::TimeHistory> history =
      ident::ReadHistoryCsvFile(flags.history);
  if (!history.ok()) return history.status();
  return ident::IdentifyForced(*history, options);
}

void PrintTable(const ident::IdentificationResult& r, const IdentifyFlags& f,
                std::ostream& out) {
  out << absl::StrFormat("history   %s\n", f.history);
  if (f.motion == "free") {
    out << absl::StrFormat(
        "motion    free vibration, I* = %g, c* = %g, response %s", f.inertia,
        f.damping, r.regime);
    if (r.frequency > 0) out << absl::StrFormat(", nu = %.6g", r.frequency);
    out << absl::StrFormat(
        "\nwindow    t* = [%.6g, %.6g], %d oscillation cycles\n",
        r.window_start, r.window_end, r.cycles_used);
  } else {
    out << absl::StrFormat(
        "motion    %s, k = %.6g, amplitude %.6g deg, mean %.4f deg\n", f.motion,
        r.frequency, r.amplitude_deg, r.mean_deg);
    out << absl::StrFormat(
        "window    t* = [%.6g, %.6g], %d whole cycles, harmonics %.2f%%, "
        "cycle spread %.2f%%\n",
        r.window_start, r.window_end, r.cycles_used, 100 * r.harmonic_ratio,
        100 * r.cycle_spread);
  }
  out << "\n";
  PrintDerivativeTable(r.derivatives, true, out);
  if (!r.warnings.empty()) {
    out << "\nwarnings\n";
    for (const auto& w : r.warnings) out << "  - " << w << "\n";
  }
}

}  // namespace

CLI::App* AddIdentifyCommand(CLI::App& app, IdentifyFlags& flags) {
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Identify stability derivatives from a time history (CSV with columns "
      "t, alpha_deg, theta_deg, q, CN, CA, Cm; others ignored)");
  cmd->add_option("--history", flags.history, "CSV time history")
      ->required()
      ->type_name(kFileValue);
  cmd->add_option("--motion", flags.motion, "pitch, plunge, flap or free")
      ->required()
      ->type_name(ChoiceValue({"pitch", "plunge", "flap", "free"}));
  flags.k_option = cmd->add_option(
      "--k", flags.k, "reduced frequency k = w L/V (default: estimated)");
  flags.amplitude_option =
      cmd->add_option("--amplitude-deg", flags.amplitude_deg,
                      "motion amplitude, degrees (default: estimated)");
  flags.mean_option = cmd->add_option(
      "--mean-deg", flags.mean_deg, "mean angle, degrees (default: estimated)");
  flags.inertia_option =
      cmd->add_option("--inertia", flags.inertia, "free motion: I*");
  flags.damping_option =
      cmd->add_option("--damping", flags.damping, "free motion: c*");
  flags.skip_option = cmd->add_option(
      "--skip-cycles", flags.skip_cycles,
      "whole cycles to discard as transient (default: detected)");
  cmd->add_option("--methods", flags.methods,
                  "comma-separated: integral,fft,czt,phase,regression (forced) "
                  "or fit,logdec,regression (free); default all");
  cmd->add_option("--normalization", flags.normalization,
                  "rate derivatives per L/V (default) or L/2V")
      ->type_name(ChoiceValue({"L/V", "L/2V"}));
  cmd->add_flag("--json", flags.json, "machine-readable output");
  cmd->footer(
      "Examples:\n"
      "  dynderiv identify --history out/demo/history.csv --motion pitch\n"
      "  dynderiv identify --history out/demo/history.csv --motion pitch "
      "--skip-cycles 1 --methods integral,fft --normalization L/2V --json\n"
      "  dynderiv identify --history free.csv --motion free --inertia 40 "
      "--damping 0");
  return cmd;
}

nlohmann::json IdentificationToJson(const ident::IdentificationResult& r,
                                    const std::string& motion) {
  nlohmann::json j = {{"motion", motion},
                      {"derivatives", DerivativesJson(r.derivatives)},
                      {"frequency", r.frequency},
                      {"cycles_used", r.cycles_used},
                      {"window", {r.window_start, r.window_end}},
                      {"warnings", r.warnings}};
  if (motion == "free") {
    j["regime"] = r.regime;
  } else {
    j["amplitude_deg"] = r.amplitude_deg;
    j["mean_deg"] = r.mean_deg;
    j["harmonic_ratio"] = r.harmonic_ratio;
    j["cycle_spread"] = r.cycle_spread;
  }
  return j;
}

int RunIdentify(const IdentifyFlags& flags, std::ostream& out,
                std::ostream& err) {
  auto fail = [&](const absl::Status& s) {
    err << "dynderiv identify: error: " << s.message() << "\n";
    return ExitCodeFor(s);
  };
  absl::StatusOr<ident::Normalization> normalization =
      ident::ParseNormalization(flags.normalization);
  if (!normalization.ok()) {
    return fail(absl::InvalidArgumentError(
        absl::StrCat("--normalization: ", normalization.status().message())));
  }
  absl::StatusOr<ident::IdentificationResult> result = Identify(flags);
  if (!result.ok()) return fail(result.status());
  // The identification speaks per L/V; the reader asked for this.
  result->derivatives =
      ident::ToNormalization(std::move(result->derivatives), *normalization);
  if (flags.json) {
    out << IdentificationToJson(*result, flags.motion).dump(2) << "\n";
  } else {
    PrintTable(*result, flags, out);
  }
  return 0;
}

}  // namespace dynderiv::client
