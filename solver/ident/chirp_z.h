#ifndef DYNDERIV_SOLVER_IDENT_CHIRP_Z_H_
#define DYNDERIV_SOLVER_IDENT_CHIRP_Z_H_

#include <complex>
#include <vector>

namespace dynderiv::ident {

// Chirp-z transform (Rabiner, Schafer & Rader 1969) by Bluestein's
// convolution: X_k = Σ_n x_n·e^{−i(ω_0 + k·Δω)·n·Δt}, k = 0..M−1, i.e. the
// spectrum of uniformly sampled data on a band of M frequencies starting at
// ω_0 — a zoom FFT at O((N + M) log(N + M)) cost.
// REQUIRES: !x.empty(), m >= 1, dt > 0.
std::vector<std::complex<double>> ChirpZ(
    const std::vector<std::complex<double>>& x, int m, double omega0,
    double delta_omega, double dt);

}  // namespace dynderiv::ident

#endif  // DYNDERIV_SOLVER_IDENT_CHIRP_Z_H_
