#ifndef DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_
#define DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_

#include <vector>

namespace dynderiv::time {

// The time-spectral representation of a periodic function by its values at
// K = 2N + 1 equally spaced instants t_j = j·T/K of one period T = 2π/ω: the
// trigonometric polynomial of degree N through them, its derivative at the
// instants (Gopinath & Jameson, "Time spectral method for periodic unsteady
// computations over two- and three-dimensional bodies", AIAA 2005-1220,
// eq. 9) and its Fourier coefficients. The harmonic balance of Hall, Thomas
// & Clark (AIAA J. 40(5), 2002) in its time-domain form.
class TimeSpectralOperator {
 public:
  // REQUIRES: harmonics >= 1, omega > 0.
  TimeSpectralOperator(int harmonics, double omega);

  int harmonics() const { return harmonics_; }
  int instants() const { return 2 * harmonics_ + 1; }
  double omega() const { return omega_; }
  double period() const;
  // t_j − t_0, the instant's offset into the period.
  double Offset(int j) const;

  // d/dt at instant j of the polynomial through the values f_m at the
  // instants: Σ_m D_jm f_m. D_jj = 0, so an instant's own value does not
  // enter its derivative; |eigenvalues| ≤ N·ω (spectral_radius).
  double Derivative(int j, int m) const { return d_[j * instants() + m]; }
  double spectral_radius() const { return harmonics_ * omega_; }

  // The polynomial at t − t_0 = `offset` (any real offset: it is periodic).
  // REQUIRES: values.size() == instants().
  double Interpolate(const std::vector<double>& values, double offset) const;

  // f(t) = a_0 + Σ_n [a_n cos(nω(t − t_0)) + b_n sin(nω(t − t_0))], n = 1..N.
  struct Fourier {
    double mean = 0.0;
    std::vector<double> cosine, sine;  // index n − 1
  };
  Fourier Coefficients(const std::vector<double>& values) const;

 private:
  int harmonics_;
  double omega_;
  std::vector<double> d_;  // K × K, row-major
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_
