#include "solver/ident/chirp_z.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

namespace dynderiv::ident {
namespace {

// Second method: the direct O(N·M) sum the transform stands for.
std::complex<double> DirectSum(const std::vector<std::complex<double>>& x,
                               double omega, double dt) {
  std::complex<double> sum = 0.0;
  for (size_t n = 0; n < x.size(); ++n) {
    sum += x[n] * std::polar(1.0, -omega * static_cast<double>(n) * dt);
  }
  return sum;
}

TEST(ChirpZTest, MatchesDirectSumOnABand) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<std::complex<double>> x(301);
  for (auto& v : x) v = {g(rng), g(rng)};
  const double dt = 0.07, omega0 = 1.3, d_omega = 0.011;
  const int bins = 57;
  const auto X = ChirpZ(x, bins, omega0, d_omega, dt);
  ASSERT_EQ(X.size(), static_cast<size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    const auto expected = DirectSum(x, omega0 + k * d_omega, dt);
    EXPECT_NEAR(std::abs(X[k] - expected), 0.0,
                1e-10 * std::abs(expected) + 1e-10)
        << "bin " << k;
  }
}

TEST(ChirpZTest, PureToneOverWholeCyclesPeaksAtItsFrequency) {
  const int n = 400;
  const double dt = 0.05, omega = 2.0 * M_PI * 5 / (n * dt);  // 5 cycles
  std::vector<std::complex<double>> x(n);
  // A complex tone: no negative-frequency image to pull the peak aside.
  for (int j = 0; j < n; ++j) x[j] = std::polar(1.0, omega * j * dt);
  const auto X = ChirpZ(x, 41, 0.9 * omega, 0.005 * omega, dt);
  size_t peak = 0;
  for (size_t k = 0; k < X.size(); ++k) {
    if (std::abs(X[k]) > std::abs(X[peak])) peak = k;
  }
  EXPECT_EQ(peak, 20u);
  EXPECT_NEAR(std::abs(X[20]), n, 1e-9 * n);
}

}  // namespace
}  // namespace dynderiv::ident
