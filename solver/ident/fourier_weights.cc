#include "solver/ident/fourier_weights.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dynderiv::ident {
namespace {

// g0(z) = (e^z − 1)/z and g1(z) = (e^z(z − 1) + 1)/z² — the moments
// ∫_0^1 e^{zv} dv and ∫_0^1 v·e^{zv} dv — by Taylor series near 0, where the
// closed forms cancel catastrophically.
void Moments(std::complex<double> z, std::complex<double>& g0,
             std::complex<double>& g1) {
  if (std::abs(z) < 0.5) {
    std::complex<double> term = 1.0;  // z^n / n!
    g0 = 0.0;
    g1 = 0.0;
    for (int n = 0; n < 25; ++n) {
      g0 += term / static_cast<double>(n + 1);
      g1 += term / static_cast<double>(n + 2);
      term *= z / static_cast<double>(n + 1);
    }
    return;
  }
  const std::complex<double> e = std::exp(z);
  g0 = (e - 1.0) / z;
  g1 = (e * (z - 1.0) + 1.0) / (z * z);
}

}  // namespace

std::vector<std::complex<double>> FourierWeights(std::span<const double> t,
                                                 double a, double b,
                                                 double omega) {
  assert(t.size() >= 2 && a < b && t.front() <= a && b <= t.back());
  std::vector<std::complex<double>> w(t.size(), 0.0);
  const size_t first =
      static_cast<size_t>(std::upper_bound(t.begin(), t.end(), a) - t.begin());
  const size_t start = first == 0 ? 0 : first - 1;
  for (size_t j = start; j + 1 < t.size() && t[j] < b; ++j) {
    const double lo = std::max(a, t[j]);
    const double hi = std::min(b, t[j + 1]);
    if (hi <= lo) continue;
    const double h = t[j + 1] - t[j];
    const double length = hi - lo;
    // With u = s − lo: I0 = ∫_0^L e^{−iωu} du, I1 = ∫_0^L u·e^{−iωu} du.
    std::complex<double> g0, g1;
    Moments(std::complex<double>(0.0, -omega * length), g0, g1);
    const std::complex<double> i0 = length * g0;
    const std::complex<double> i1 = length * length * g1;
    const std::complex<double> shift = std::polar(1.0 / h, -omega * lo);
    // Hat functions of the linear interpolant: (t_{j+1} − s)/h, (s − t_j)/h.
    w[j] += shift * ((t[j + 1] - lo) * i0 - i1);
    w[j + 1] += shift * ((lo - t[j]) * i0 + i1);
  }
  return w;
}

}  // namespace dynderiv::ident
