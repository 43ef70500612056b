#ifndef DYNDERIV_SOLVER_NUMERICS_ARC_LENGTH_H_
#define DYNDERIV_SOLVER_NUMERICS_ARC_LENGTH_H_

#include <functional>
#include <vector>

namespace dynderiv::numerics {

// Arc length s(t) = ∫ speed dt of a parametric curve and its inverse t(s),
// for placing points at prescribed distances along a curve. Each interval
// between breakpoints is integrated by composite 5-point Gauss–Legendre; the
// inverse is a safeguarded Newton iteration to round-off.
class ArcLengthTable {
 public:
  // REQUIRES: breakpoints strictly increasing (>= 2), speed(t) > 0 inside.
  ArcLengthTable(std::function<double(double)> speed,
                 std::vector<double> breakpoints, int pieces_per_interval);

  double Total() const { return arc_.back(); }
  // REQUIRES: 0 <= s <= Total(). Returns the parameter t with s(t) = s.
  double ParameterAt(double s) const;

 private:
  double Integral(double a, double b) const;

  std::function<double(double)> speed_;
  std::vector<double> breakpoints_;
  std::vector<double> arc_;  // s at each breakpoint
  int pieces_;
};

}  // namespace dynderiv::numerics

#endif  // DYNDERIV_SOLVER_NUMERICS_ARC_LENGTH_H_
