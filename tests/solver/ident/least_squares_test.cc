#include "solver/ident/least_squares.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynderiv::ident {
namespace {

// Straight-line regression against the textbook closed forms
// slope = Sxy/Sxx, SE(slope) = σ/√Sxx.
TEST(LeastSquaresTest, StraightLineMatchesClosedForm) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> y = {1.1, 2.9, 5.2, 7.1, 8.8, 11.2, 12.9};
  Eigen::MatrixXd A(7, 2);
  Eigen::VectorXd b(7);
  double mx = 0, my = 0;
  for (int i = 0; i < 7; ++i) {
    A.row(i) << 1.0, x[i];
    b(i) = y[i];
    mx += x[i] / 7;
    my += y[i] / 7;
  }
  double sxx = 0, sxy = 0;
  for (int i = 0; i < 7; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const double slope = sxy / sxx, intercept = my - slope * mx;
  double rss = 0;
  for (int i = 0; i < 7; ++i) {
    rss += std::pow(y[i] - intercept - slope * x[i], 2);
  }
  const double sigma = std::sqrt(rss / 5);
  auto fit = FitLeastSquares(A, b, "line");
  ASSERT_TRUE(fit.ok()) << fit.status();
  EXPECT_NEAR(fit->coef(1), slope, 1e-12);
  EXPECT_NEAR(fit->coef(0), intercept, 1e-12);
  EXPECT_NEAR(fit->StdError(1), sigma / std::sqrt(sxx), 1e-12);
  EXPECT_EQ(fit->dof, 5);
}

TEST(LeastSquaresTest, RejectsDependentColumns) {
  Eigen::MatrixXd A(5, 2);
  for (int i = 0; i < 5; ++i) A.row(i) << i, 2.0 * i;
  auto fit = FitLeastSquares(A, Eigen::VectorXd::Ones(5), "test");
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.status().message().find("linearly dependent"),
            std::string::npos);
}

}  // namespace
}  // namespace dynderiv::ident
