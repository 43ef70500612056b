#ifndef DYNDERIV_SOLVER_RUN_PROGRESS_PRINTER_H_
#define DYNDERIV_SOLVER_RUN_PROGRESS_PRINTER_H_

#include <ostream>
#include <string>

#include "solver/run/run_observer.h"

namespace dynderiv::run {

// Progress lines for a person watching a terminal: the steady residual
// and loads every N pseudo-time iterations, the step, cycle, α, Cm, inner
// residual, elapsed time and ETA every N physical steps, and the
// derivatives of each identified cycle — of a harmonic balance, the
// iterations and derivatives of each of its solves.
class ProgressPrinter : public RunObserver {
 public:
  // Rate derivatives are shown per `normalization`.
  // REQUIRES: every >= 1.
  ProgressPrinter(std::ostream& out, int every,
                  ident::Normalization normalization)
      : out_(out), every_(every), normalization_(normalization) {}

  // A harmonic balance reports its solves where time marching reports
  // steps and cycles (OnProgress and OnCycle count solves and harmonics).
  void set_harmonic_balance(bool on) { harmonic_balance_ = on; }

  void OnIteration(int iteration, double residual,
                   const loads::Coefficients& coefficients) override;
  void OnStep(const StepSample& sample) override;
  void OnProgress(const RunProgress& progress) override;
  void OnCycle(int cycle, const ident::IdentificationResult& result) override;

 private:
  std::ostream& out_;
  int every_;
  ident::Normalization normalization_;
  double last_cm_ = 0.0, last_alpha_ = 0.0;
  bool harmonic_balance_ = false;
};

// "42s", "3m05s", "1h02m".
std::string FormatDuration(double seconds);

}  // namespace dynderiv::run

#endif  // DYNDERIV_SOLVER_RUN_PROGRESS_PRINTER_H_
