#ifndef DYNDERIV_SOLVER_NUMERICS_CUBIC_SPLINE_H_
#define DYNDERIV_SOLVER_NUMERICS_CUBIC_SPLINE_H_

#include <cstddef>
#include <vector>

namespace dynderiv::numerics {

// Natural cubic spline through (x_i, y_i) (de Boor, "A Practical Guide to
// Splines", 1978, ch. IV). Linear in y, which the identification relies on:
// resampling the response and the regressors with the same spline keeps an
// exact linear relation exact.
class CubicSpline {
 public:
  // REQUIRES: x strictly increasing, x.size() == y.size() >= 2.
  CubicSpline(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  // dy/dx of the spline.
  double Derivative(double x) const;
  // d²y/dx² of the spline (piecewise linear).
  double SecondDerivative(double x) const;

  // ∫ from x_0 to x_i of the spline, for every knot i.
  std::vector<double> CumulativeIntegral() const;

 private:
  std::size_t Interval(double x) const;

  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> m_;  // second derivatives at the knots
};

}  // namespace dynderiv::numerics

#endif  // DYNDERIV_SOLVER_NUMERICS_CUBIC_SPLINE_H_
