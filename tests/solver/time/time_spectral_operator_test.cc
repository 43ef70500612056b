// The spectral derivative, interpolation and Fourier coefficients against
// trigonometric polynomials, which they must reproduce to round-off up to
// degree N, and the aliasing they must show beyond it.
#include "solver/time/time_spectral_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace dynderiv::time {
namespace {

// f(t) = 0.3 + Σ_n (a_n cos nωt + b_n sin nωt) with a_n = 1/n, b_n = −0.5n.
double F(double t, double omega, int degree) {
  double f = 0.3;
  for (int n = 1; n <= degree; ++n) {
    f += std::cos(n * omega * t) / n - 0.5 * n * std::sin(n * omega * t);
  }
  return f;
}
double DF(double t, double omega, int degree) {
  double f = 0.0;
  for (int n = 1; n <= degree; ++n) {
    f += -omega * std::sin(n * omega * t) -
         0.5 * n * n * omega * std::cos(n * omega * t);
  }
  return f;
}

std::vector<double> Sample(const TimeSpectralOperator& op, int degree) {
  std::vector<double> v;
  for (int j = 0; j < op.instants(); ++j) {
    v.push_back(F(op.Offset(j), op.omega(), degree));
  }
  return v;
}

TEST(TimeSpectralOperatorTest, DifferentiatesTrigonometricPolynomialsExactly) {
  for (int n : {1, 2, 3, 7, 10}) {
    const TimeSpectralOperator op(n, 0.37);
    const std::vector<double> f = Sample(op, n);
    for (int j = 0; j < op.instants(); ++j) {
      double d = 0.0;
      for (int m = 0; m < op.instants(); ++m) d += op.Derivative(j, m) * f[m];
      EXPECT_NEAR(d, DF(op.Offset(j), op.omega(), n), 1e-12 * n * n)
          << "N = " << n << ", instant " << j;
      EXPECT_EQ(op.Derivative(j, j), 0.0);
    }
  }
}

TEST(TimeSpectralOperatorTest, DerivativeIsAntisymmetricWithRadiusNOmega) {
  const TimeSpectralOperator op(4, 2.0);
  for (int j = 0; j < op.instants(); ++j) {
    for (int m = 0; m < op.instants(); ++m) {
      EXPECT_NEAR(op.Derivative(j, m), -op.Derivative(m, j), 1e-14);
    }
  }
  // The eigenvalues are i·n·ω, n = −N..N: the highest harmonic sampled at
  // the instants is an eigenvector with |λ| = N·ω.
  const int k = op.instants();
  std::vector<double> c(k), s(k);
  for (int j = 0; j < k; ++j) {
    c[j] = std::cos(4 * op.omega() * op.Offset(j));
    s[j] = std::sin(4 * op.omega() * op.Offset(j));
  }
  for (int j = 0; j < k; ++j) {
    double dc = 0.0;
    for (int m = 0; m < k; ++m) dc += op.Derivative(j, m) * c[m];
    EXPECT_NEAR(dc, -8.0 * s[j], 1e-12);  // N·ω
  }
  EXPECT_EQ(op.spectral_radius(), 8.0);
}

TEST(TimeSpectralOperatorTest, InterpolatesAndReadsFourierCoefficients) {
  const TimeSpectralOperator op(3, 1.3);
  const std::vector<double> f = Sample(op, 3);
  for (double t : {0.0, 0.11, 1.7, 4.2, -3.0, op.Offset(2)}) {
    EXPECT_NEAR(op.Interpolate(f, t), F(t, op.omega(), 3), 1e-12) << t;
  }
  const TimeSpectralOperator::Fourier c = op.Coefficients(f);
  EXPECT_NEAR(c.mean, 0.3, 1e-14);
  for (int n = 1; n <= 3; ++n) {
    EXPECT_NEAR(c.cosine[n - 1], 1.0 / n, 1e-13);
    EXPECT_NEAR(c.sine[n - 1], -0.5 * n, 1e-13);
  }
}

// A harmonic above N is aliased: with 2N + 1 instants, cos((2N+1−1)ωt) =
// cos((K−1)ωt) reads as cos(ωt) (K = 2N + 1), which is what the
// harmonic-balance truncation error is made of.
TEST(TimeSpectralOperatorTest, AliasesHarmonicsAboveN) {
  const TimeSpectralOperator op(2, 1.0);
  std::vector<double> f;
  for (int j = 0; j < op.instants(); ++j) {
    f.push_back(std::cos(4 * op.Offset(j)));
  }
  const TimeSpectralOperator::Fourier c = op.Coefficients(f);
  EXPECT_NEAR(c.cosine[0], 1.0, 1e-13);
  EXPECT_NEAR(c.cosine[1], 0.0, 1e-13);
}

// Oversampled (M > 2N + 1 instants, odd or even M): the fit of degree N is
// still exact on a polynomial of degree N, its derivative too, and the
// projection leaves such samples unchanged.
TEST(TimeSpectralOperatorTest, OversampledFitIsExactUpToN) {
  for (int m : {6, 7, 8, 15}) {
    const TimeSpectralOperator op(2, 0.37, m);
    ASSERT_TRUE(op.oversampled());
    ASSERT_EQ(op.instants(), m);
    const std::vector<double> f = Sample(op, 2);
    for (int j = 0; j < m; ++j) {
      double d = 0.0, p = 0.0;
      for (int l = 0; l < m; ++l) {
        d += op.Derivative(j, l) * f[l];
        p += op.Project(j, l) * f[l];
        EXPECT_NEAR(op.Derivative(j, l), -op.Derivative(l, j), 1e-14);
      }
      EXPECT_NEAR(d, DF(op.Offset(j), op.omega(), 2), 1e-12) << m << " " << j;
      EXPECT_NEAR(p, f[j], 1e-13) << m << " " << j;
      EXPECT_EQ(op.Derivative(j, j), 0.0);
    }
    for (double t : {0.0, 0.11, 4.2, -3.0}) {
      EXPECT_NEAR(op.Interpolate(f, t), F(t, op.omega(), 2), 1e-12) << t;
    }
    const TimeSpectralOperator::Fourier c = op.Coefficients(f);
    EXPECT_NEAR(c.cosine[1], 0.5, 1e-13);
    EXPECT_NEAR(c.sine[1], -1.0, 1e-13);
  }
}

// factor·(2N + 1) up to an odd count: an even one would hold half as many
// distinct states of a symmetric body's pitch.
TEST(TimeSpectralOperatorTest, OversampledInstantsAreOdd) {
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(1, 1.0), 3);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(3, 0.0), 7);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(1, 2.0), 7);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(2, 2.0), 11);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(1, 3.0), 9);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(2, 1.4), 7);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(1, 7.0 / 3.0), 7);
  EXPECT_EQ(TimeSpectralOperator::OversampledInstants(1, 1.01), 5);
}

// What oversampling is for: the harmonic that AliasesHarmonicsAboveN reads
// as the first is removed by the projection onto N harmonics once the
// instants resolve it (M > 4 + N), and the derivative of the fit ignores
// it.
TEST(TimeSpectralOperatorTest, OversampledProjectionRemovesHarmonicsAboveN) {
  const TimeSpectralOperator op(2, 1.0, 15);
  std::vector<double> f;
  for (int j = 0; j < op.instants(); ++j) {
    f.push_back(std::cos(4 * op.Offset(j)) + std::sin(op.Offset(j)));
  }
  const TimeSpectralOperator::Fourier c = op.Coefficients(f);
  EXPECT_NEAR(c.cosine[0], 0.0, 1e-13);
  EXPECT_NEAR(c.sine[0], 1.0, 1e-13);
  for (int j = 0; j < op.instants(); ++j) {
    double p = 0.0, d = 0.0;
    for (int m = 0; m < op.instants(); ++m) {
      p += op.Project(j, m) * f[m];
      d += op.Derivative(j, m) * f[m];
    }
    EXPECT_NEAR(p, std::sin(op.Offset(j)), 1e-13);
    EXPECT_NEAR(d, std::cos(op.Offset(j)), 1e-13);
  }
}

}  // namespace
}  // namespace dynderiv::time
