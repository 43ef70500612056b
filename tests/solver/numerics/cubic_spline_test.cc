#include "solver/numerics/cubic_spline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::numerics {
namespace {

TEST(CubicSplineTest, ReproducesLinearDataExactly) {
  const std::vector<double> x = {0.0, 0.3, 1.1, 1.2, 2.5};
  std::vector<double> y;
  for (double v : x) y.push_back(3.0 - 2.0 * v);
  const CubicSpline s(x, y);
  for (double v : {0.1, 0.77, 1.15, 2.4}) {
    EXPECT_NEAR(s(v), 3.0 - 2.0 * v, 1e-14);
  }
  const auto integral = s.CumulativeIntegral();
  EXPECT_NEAR(integral.back(), 3.0 * 2.5 - 2.5 * 2.5, 1e-13);
}

// Fourth-order convergence of the integral for a smooth function away from
// the natural end conditions' influence: the error must fall by ~16 per
// halving (at least 12, allowing for the O(h²) end effect decaying).
TEST(CubicSplineTest, IntegralConvergesAtHighOrder) {
  auto error = [](int n) {
    std::vector<double> x, y;
    for (int i = 0; i <= n; ++i) {
      x.push_back(static_cast<double>(i) / n);
      y.push_back(std::sin(M_PI * x.back()));  // natural ends: y'' = 0 at 0, 1
    }
    return std::abs(CubicSpline(x, y).CumulativeIntegral().back() - 2 / M_PI);
  };
  const double e1 = error(32), e2 = error(64);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e2, 1e-7);
}

// The derivatives must agree with a centred difference of the spline itself
// (an independent evaluation), and converge to the function's at O(h^3).
TEST(CubicSplineTest, DerivativesMatchTheSplineAndTheFunction) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(i / 40.0);
    y.push_back(std::sin(M_PI * x.back()));
  }
  const CubicSpline s(x, y);
  const double h = 1e-5;
  for (double v : {0.013, 0.31, 0.5, 0.777, 0.99}) {
    EXPECT_NEAR(s.Derivative(v), (s(v + h) - s(v - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(s.SecondDerivative(v),
                (s.Derivative(v + h) - s.Derivative(v - h)) / (2 * h), 1e-5);
    EXPECT_NEAR(s.Derivative(v), M_PI * std::cos(M_PI * v), 1e-4);
  }
}

}  // namespace
}  // namespace dynderiv::numerics
