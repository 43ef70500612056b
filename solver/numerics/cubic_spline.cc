#include "solver/numerics/cubic_spline.h"

#include <algorithm>
#include <cassert>

namespace dynderiv::numerics {

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), m_(x_.size(), 0.0) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
  const size_t n = x_.size();
  if (n < 3) return;
  // Thomas algorithm for the tridiagonal system of interior second
  // derivatives with m_0 = m_{n-1} = 0.
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1];
    const double h1 = x_[i + 1] - x_[i];
    const double rhs =
        6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
  }
}

size_t CubicSpline::Interval(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const size_t hi = static_cast<size_t>(it - x_.begin());
  return std::clamp<size_t>(hi, 1, x_.size() - 1) - 1;
}

double CubicSpline::operator()(double x) const {
  const size_t i = Interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h;
  const double b = (x - x_[i]) / h;
  return a * y_[i] + b * y_[i + 1] +
         ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

double CubicSpline::Derivative(double x) const {
  const size_t i = Interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h;
  const double b = (x - x_[i]) / h;
  return (y_[i + 1] - y_[i]) / h +
         ((1.0 - 3.0 * a * a) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h /
             6.0;
}

double CubicSpline::SecondDerivative(double x) const {
  const size_t i = Interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h;
  return a * m_[i] + (1.0 - a) * m_[i + 1];
}

std::vector<double> CubicSpline::CumulativeIntegral() const {
  std::vector<double> integral(x_.size(), 0.0);
  for (size_t i = 0; i + 1 < x_.size(); ++i) {
    const double h = x_[i + 1] - x_[i];
    integral[i + 1] = integral[i] + 0.5 * h * (y_[i] + y_[i + 1]) -
                      h * h * h * (m_[i] + m_[i + 1]) / 24.0;
  }
  return integral;
}

}  // namespace dynderiv::numerics
