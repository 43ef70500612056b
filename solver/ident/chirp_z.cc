#include "solver/ident/chirp_z.h"

#include <cmath>
#include <unsupported/Eigen/FFT>

namespace dynderiv::ident {
namespace {

// e^{−i·θ·n²/2} with n² formed exactly in integers before the product, so
// the phase stays accurate for long records.
std::complex<double> Chirp(double theta, long long n) {
  const double n2 = static_cast<double>(n * n);
  return std::polar(1.0, -0.5 * theta * n2);
}

}  // namespace

std::vector<std::complex<double>> ChirpZ(
    const std::vector<std::complex<double>>& x, int m, double omega0,
    double delta_omega, double dt) {
  const long long n = static_cast<long long>(x.size());
  const double theta = delta_omega * dt;  // W = e^{−iθ}
  size_t length = 1;
  while (length < static_cast<size_t>(n + m - 1)) length <<= 1;

  std::vector<std::complex<double>> y(length, 0.0);
  for (long long j = 0; j < n; ++j) {
    y[j] = x[j] * std::polar(1.0, -omega0 * dt * static_cast<double>(j)) *
           Chirp(theta, j);
  }
  std::vector<std::complex<double>> v(length, 0.0);
  for (long long j = 0; j < m; ++j) v[j] = std::conj(Chirp(theta, j));
  for (long long j = 1; j < n; ++j) {
    v[length - j] = std::conj(Chirp(theta, j));
  }

  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> yf, vf, conv;
  fft.fwd(yf, y);
  fft.fwd(vf, v);
  for (size_t j = 0; j < length; ++j) yf[j] *= vf[j];
  fft.inv(conv, yf);

  std::vector<std::complex<double>> out(m);
  for (long long k = 0; k < m; ++k) out[k] = conv[k] * Chirp(theta, k);
  return out;
}

}  // namespace dynderiv::ident
