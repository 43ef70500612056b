#include "solver/time/time_spectral_operator.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace dynderiv::time {

TimeSpectralOperator::TimeSpectralOperator(int harmonics, double omega,
                                           int instants)
    : harmonics_(harmonics),
      instants_(instants == 0 ? 2 * harmonics + 1 : instants),
      omega_(omega) {
  assert(harmonics >= 1 && omega > 0.0 && instants_ >= 2 * harmonics + 1);
  const int k = instants_;
  d_.assign(size_t(k) * k, 0.0);
  p_.assign(size_t(k) * k, 0.0);
  for (int j = 0; j < k; ++j) {
    for (int m = 0; m < k; ++m) {
      p_[j * k + m] =
          oversampled() ? Kernel(Offset(j) - Offset(m)) : (j == m ? 1.0 : 0.0);
      if (j == m) continue;
      const int l = j - m;
      if (!oversampled()) {
        // For odd K = 2N + 1: D_jm = (ω/2)·(−1)^(j−m) / sin(π(j−m)/K).
        const double sign = (l % 2 == 0) ? 1.0 : -1.0;
        d_[j * k + m] =
            0.5 * omega_ * sign / std::sin(std::numbers::pi * l / double(k));
        continue;
      }
      // The derivative of the kernel at τ = t_j − t_m.
      double sum = 0.0;
      for (int n = 1; n <= harmonics_; ++n) {
        sum += n * std::sin(2.0 * std::numbers::pi * n * l / double(k));
      }
      d_[j * k + m] = -2.0 * omega_ * sum / k;
    }
  }
}

int TimeSpectralOperator::OversampledInstants(int harmonics, double factor) {
  assert(harmonics >= 1);
  if (factor <= 1.0) return 2 * harmonics + 1;
  // Less a little, so that a factor given as 7/3 in decimals is 7.
  int m = int(std::ceil(factor * (2 * harmonics + 1) - 1e-9));
  if (m % 2 == 0) ++m;
  return m;
}

double TimeSpectralOperator::Kernel(double tau) const {
  double sum = 1.0;
  for (int n = 1; n <= harmonics_; ++n) {
    sum += 2.0 * std::cos(n * omega_ * tau);
  }
  return sum / instants_;
}

double TimeSpectralOperator::period() const {
  return 2.0 * std::numbers::pi / omega_;
}

double TimeSpectralOperator::Offset(int j) const {
  return period() * j / double(instants());
}

double TimeSpectralOperator::Interpolate(const std::vector<double>& values,
                                         double offset) const {
  assert(int(values.size()) == instants());
  const int k = instants();
  double sum = 0.0;
  if (oversampled()) {
    for (int j = 0; j < k; ++j) sum += values[j] * Kernel(offset - Offset(j));
    return sum;
  }
  // Σ_j f_j·S(t − t_j) with the Dirichlet kernel
  // S(τ) = sin(Kωτ/2) / (K·sin(ωτ/2)), S(0) = 1.
  for (int j = 0; j < k; ++j) {
    const double half = 0.5 * omega_ * (offset - Offset(j));
    const double s = std::sin(half);
    if (std::abs(s) < 1e-12) {
      // At an instant (τ a whole number of periods: S = ±1 with K odd, +1).
      sum += values[j];
      continue;
    }
    sum += values[j] * std::sin(k * half) / (k * s);
  }
  return sum;
}

TimeSpectralOperator::Fourier TimeSpectralOperator::Coefficients(
    const std::vector<double>& values) const {
  assert(int(values.size()) == instants());
  const int k = instants();
  Fourier f;
  f.cosine.assign(harmonics_, 0.0);
  f.sine.assign(harmonics_, 0.0);
  for (int j = 0; j < k; ++j) f.mean += values[j] / k;
  for (int n = 1; n <= harmonics_; ++n) {
    for (int j = 0; j < k; ++j) {
      const double phase = 2.0 * std::numbers::pi * n * j / double(k);
      f.cosine[n - 1] += 2.0 * values[j] * std::cos(phase) / k;
      f.sine[n - 1] += 2.0 * values[j] * std::sin(phase) / k;
    }
  }
  return f;
}

}  // namespace dynderiv::time
