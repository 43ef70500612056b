#ifndef DYNDERIV_SOLVER_IDENT_FOURIER_WEIGHTS_H_
#define DYNDERIV_SOLVER_IDENT_FOURIER_WEIGHTS_H_

#include <complex>
#include <span>
#include <vector>

namespace dynderiv::ident {

// Weights w_j on the raw samples such that Σ_j w_j·f_j = ∫_a^b f̃(t)·e^{−iωt} dt
// where f̃ is the piecewise-linear interpolant of (t_j, f_j): a Filon-type
// finite Fourier transform (Filon 1928), in closed form, exact for
// piecewise-linear data on any sampling,
// uniform or not, and with a window that need not fall on samples. ω = 0
// gives the trapezoidal rule on the window.
// REQUIRES: t strictly increasing, t.front() <= a < b <= t.back().
std::vector<std::complex<double>> FourierWeights(std::span<const double> t,
                                                 double a, double b,
                                                 double omega);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_FOURIER_WEIGHTS_H_
