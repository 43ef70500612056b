#ifndef DYNDERIV_SOLVER_NUMERICS_GAUSS_LEGENDRE_H_
#define DYNDERIV_SOLVER_NUMERICS_GAUSS_LEGENDRE_H_

#include <array>
#include <cstddef>

namespace dynderiv::numerics {

// 5-point Gauss–Legendre rule on [a, b]: exact for polynomials of degree <= 9.
template <typename F>
double GaussLegendre5(double a, double b, F&& f) {
  static constexpr std::array<double, 5> kNodes = {
      -0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
      0.9061798459386640};
  static constexpr std::array<double, 5> kWeights = {
      0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
      0.4786286704993665, 0.2369268850561891};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t q = 0; q < kNodes.size(); ++q) {
    sum += kWeights[q] * f(mid + half * kNodes[q]);
  }
  return sum * half;
}

// The same rule on `pieces` equal sub-intervals of [a, b].
template <typename F>
double CompositeGaussLegendre5(double a, double b, int pieces, F&& f) {
  const double h = (b - a) / pieces;
  double sum = 0.0;
  for (int m = 0; m < pieces; ++m) {
    sum += GaussLegendre5(a + m * h, a + (m + 1) * h, f);
  }
  return sum;
}

}  // namespace dynderiv::numerics

#endif  // DYNDERIV_SOLVER_NUMERICS_GAUSS_LEGENDRE_H_
