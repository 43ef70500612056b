#ifndef DYNDERIV_SOLVER_IDENT_HARMONIC_FIT_H_
#define DYNDERIV_SOLVER_IDENT_HARMONIC_FIT_H_

#include <complex>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "solver/ident/least_squares.h"

namespace dynderiv::ident {

// Least-squares fit y(t) ≈ mean + Σ_{h=1..H} Re(C_h·e^{i·h·ω·t}) on the given
// samples. The complex amplitude convention C = a_cos − i·a_sin makes the
// transfer function of a linear response the plain ratio C_out / C_in.
struct HarmonicFit {
  double mean = 0.0;
  std::vector<std::complex<double>> amplitude;  // C_1 .. C_H
  // Underlying fit; coefficients ordered [mean, a_cos1, a_sin1, a_cos2, ...].
  LinearFit fit;

  double Magnitude(int harmonic) const {
    return std::abs(amplitude[harmonic - 1]);
  }
};

// REQUIRES: t.size() == y.size(), omega > 0, harmonics >= 1.
absl::StatusOr<HarmonicFit> FitHarmonics(std::span<const double> t,
                                         std::span<const double> y,
                                         double omega, int harmonics);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_HARMONIC_FIT_H_
