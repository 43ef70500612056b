#include "solver/ident/fourier_weights.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace dynderiv::ident {
namespace {

// 4-point Gauss–Legendre on [-1, 1]: exact for the linear × exponential
// integrand to ~(ωh)^8, far below round-off for the step sizes used.
constexpr std::array<double, 4> kNodes = {
    -0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
    0.8611363115940526};
constexpr std::array<double, 4> kWeights = {
    0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
    0.3478548451374538};

}  // namespace

std::vector<std::complex<double>> FourierWeights(std::span<const double> t,
                                                 double a, double b,
                                                 double omega) {
  assert(t.size() >= 2 && a < b && t.front() <= a && b <= t.back());
  std::vector<std::complex<double>> w(t.size(), 0.0);
  const size_t first = static_cast<size_t>(
      std::upper_bound(t.begin(), t.end(), a) - t.begin());
  const size_t start = first == 0 ? 0 : first - 1;
  for (size_t j = start; j + 1 < t.size() && t[j] < b; ++j) {
    const double lo = std::max(a, t[j]);
    const double hi = std::min(b, t[j + 1]);
    if (hi <= lo) continue;
    const double h = t[j + 1] - t[j];
    const double half = 0.5 * (hi - lo);
    const double mid = 0.5 * (hi + lo);
    for (size_t g = 0; g < kNodes.size(); ++g) {
      const double s = mid + half * kNodes[g];
      const std::complex<double> kernel =
          half * kWeights[g] * std::polar(1.0, -omega * s);
      w[j] += kernel * ((t[j + 1] - s) / h);
      w[j + 1] += kernel * ((s - t[j]) / h);
    }
  }
  return w;
}

}  // namespace dynderiv::ident
