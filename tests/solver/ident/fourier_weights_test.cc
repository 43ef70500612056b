#include "solver/ident/fourier_weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace dynderiv::ident {
namespace {

// On piecewise-linear data the weights give the exact integral; compare with
// the closed form of ∫(α + βt)e^{−iωt} dt on a window that cuts samples.
TEST(FourierWeightsTest, ExactForLinearDataOnACutWindow) {
  const std::vector<double> t = {0.0, 0.4, 0.9, 1.7, 2.0, 2.9, 3.3};
  const double a = 0.25, b = 3.1, omega = 1.7, alpha = 0.7, beta = -1.3;
  const auto w = FourierWeights(t, a, b, omega);
  std::complex<double> sum = 0.0;
  for (size_t j = 0; j < t.size(); ++j) sum += w[j] * (alpha + beta * t[j]);
  const std::complex<double> i(0.0, 1.0);
  auto antiderivative = [&](double s) {
    // ∫(α + βs)e^{−iωs} ds = e^{−iωs}[i(α + βs)/ω + β/ω²].
    return std::exp(-i * omega * s) *
           (i * (alpha + beta * s) / omega + beta / (omega * omega));
  };
  const std::complex<double> exact = antiderivative(b) - antiderivative(a);
  EXPECT_NEAR(std::abs(sum - exact), 0.0, 1e-13);
}

TEST(FourierWeightsTest, ZeroFrequencyIsTheTrapezoidRule) {
  const std::vector<double> t = {0.0, 1.0, 3.0};
  const auto w = FourierWeights(t, 0.0, 3.0, 0.0);
  EXPECT_NEAR(w[0].real(), 0.5, 1e-15);
  EXPECT_NEAR(w[1].real(), 1.5, 1e-15);
  EXPECT_NEAR(w[2].real(), 1.0, 1e-15);
}

}  // namespace
}  // namespace dynderiv::ident
