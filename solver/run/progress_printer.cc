#include "solver/run/progress_printer.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "solver/run/history_channels.h"

namespace dynderiv::run {

std::string FormatDuration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) return absl::StrFormat("%dh%02dm", s / 3600, s / 60 % 60);
  if (s >= 60) return absl::StrFormat("%dm%02ds", s / 60, s % 60);
  return absl::StrFormat("%ds", s);
}

void ProgressPrinter::OnIteration(int it, double residual,
                                  const loads::Coefficients& c) {
  if (it == 1)
    out_ << "iteration   residual     CN           CA           Cm\n";
  if (it % every_ == 0) {
    out_ << absl::StrFormat("%9d  %.4e  %+.5e  %+.5e  %+.5e\n", it, residual,
                            c.CN, c.CA, c.Cm);
  }
}

void ProgressPrinter::OnStep(const StepSample& s) {
  last_cm_ = s.channels.at(channel::kCm);
  last_alpha_ = s.channels.at(channel::kAlphaDeg);
}

void ProgressPrinter::OnProgress(const RunProgress& p) {
  if (harmonic_balance_) {
    out_ << absl::StrFormat("solve %d/%d done, residual %.2e, elapsed %s\n",
                            p.step, p.max_steps, p.residual,
                            FormatDuration(p.elapsed_s));
    return;
  }
  if (p.step % every_ != 0 && p.step != p.max_steps) return;
  out_ << absl::StrFormat(
      "step %6d/%d %5.1f%%  cycle %2d  alpha %+8.4f  Cm %+.5e  residual "
      "%.2e  elapsed %s  ETA <= %s\n",
      p.step, p.max_steps, p.percent, p.cycle, last_alpha_, last_cm_,
      p.residual, FormatDuration(p.elapsed_s), FormatDuration(p.eta_s));
}

void ProgressPrinter::OnCycle(int cycle, const ident::IdentificationResult& r) {
  if (r.derivatives.empty()) return;
  out_ << (harmonic_balance_ ? absl::StrCat(cycle, " harmonics:")
                             : absl::StrCat("cycle ", cycle, ":"));
  for (const auto& d : ident::ToNormalization(r.derivatives, normalization_)) {
    if (d.method == r.derivatives.front().method) {
      out_ << absl::StrFormat("  %s = %.6g", d.name, d.value);
    }
  }
  out_ << "  (" << r.derivatives.front().method << ")\n";
}

}  // namespace dynderiv::run
