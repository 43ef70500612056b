#ifndef DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_
#define DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_

#include <vector>

namespace dynderiv::time {

// The time-spectral representation of a periodic function by its values at
// M equally spaced instants t_j = j·T/M of one period T = 2π/ω: the
// trigonometric polynomial of degree N that fits them (through them for
// M = 2N + 1; their least-squares fit, the truncated discrete Fourier
// series, for M > 2N + 1), its derivative at the instants (Gopinath &
// Jameson, "Time spectral method for periodic unsteady computations over
// two- and three-dimensional bodies", AIAA 2005-1220, eq. 9, for
// M = 2N + 1) and its Fourier coefficients. The harmonic balance of Hall,
// Thomas & Clark (AIAA J. 40(5), 2002) in its time-domain form; M > 2N + 1
// is its oversampled form (Lindblad, Frey, Junge, Ashcroft & Andersson,
// "Minimizing aliasing in multiple frequency harmonic balance
// computations", J. Sci. Comput. 91:65, 2022).
class TimeSpectralOperator {
 public:
  // `instants` 0 means 2·harmonics + 1.
  // REQUIRES: harmonics >= 1, omega > 0, instants 0 or >= 2·harmonics + 1.
  TimeSpectralOperator(int harmonics, double omega, int instants = 0);

  // The instants of N harmonics oversampled by `factor`: factor·(2N + 1)
  // rounded up to an odd count (2N + 1 for factor <= 1). A pitch or plunge of a
  // body symmetric about α = 0 mirrors its state half a period on, so an even
  // M holds only M/2 distinct states (measured on the ANSR demo: M = 6
  // read CN_q + CN_α̇ as M = 3 did, 2.4 % high; docs/harmonic_balance.md).
  static int OversampledInstants(int harmonics, double factor);

  int harmonics() const { return harmonics_; }
  int instants() const { return instants_; }
  // More instants than the harmonics need: Project is not the identity.
  bool oversampled() const { return instants_ > 2 * harmonics_ + 1; }
  double omega() const { return omega_; }
  double period() const;
  // t_j − t_0, the instant's offset into the period.
  double Offset(int j) const;

  // d/dt at instant j of the polynomial that fits the values f_m at the
  // instants: Σ_m D_jm f_m (oversampled, the fit's derivative, so D holds
  // the projection: D = D·P). D_jj = 0, so an instant's own value does not
  // enter its derivative; |eigenvalues| ≤ N·ω (spectral_radius).
  double Derivative(int j, int m) const { return d_[j * instants() + m]; }
  double spectral_radius() const { return harmonics_ * omega_; }
  // The fitted polynomial at instant j: Σ_m P_jm f_m, the projection of
  // the instants' values onto N harmonics (P = I for M = 2N + 1).
  double Project(int j, int m) const { return p_[j * instants() + m]; }

  // The fitted polynomial at t − t_0 = `offset` (any real offset: it is
  // periodic).
  // REQUIRES: values.size() == instants().
  double Interpolate(const std::vector<double>& values, double offset) const;

  // f(t) = a_0 + Σ_n [a_n cos(nω(t − t_0)) + b_n sin(nω(t − t_0))], n = 1..N.
  struct Fourier {
    double mean = 0.0;
    std::vector<double> cosine, sine;  // index n − 1
  };
  Fourier Coefficients(const std::vector<double>& values) const;

 private:
  // The fitted polynomial's weight of the value at t_m at time t_m + τ:
  // (1/M)·[1 + 2·Σ_{n=1..N} cos(nωτ)].
  double Kernel(double tau) const;

  int harmonics_;
  int instants_;
  double omega_;
  std::vector<double> d_, p_;  // M × M, row-major
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_TIME_SPECTRAL_OPERATOR_H_
