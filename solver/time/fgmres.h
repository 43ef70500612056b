#ifndef DYNDERIV_SOLVER_TIME_FGMRES_H_
#define DYNDERIV_SOLVER_TIME_FGMRES_H_

#include <cstdint>
#include <functional>
#include <vector>

namespace dynderiv::time {

// x·y summed in fixed chunks, so the value does not depend on the number of
// threads (the Krylov solver's results must not either).
// REQUIRES: x.size() == y.size().
double ChunkedDot(const std::vector<double>& x, const std::vector<double>& y);

struct KrylovReport {
  int iterations = 0;
  double initial_norm = 0.0;  // ‖b‖
  double final_norm = 0.0;    // ‖b − A·x‖, from the Arnoldi recurrence
};

// Flexible GMRES (Saad, SIAM J. Sci. Comput. 14(2), 1993): right
// preconditioned, the preconditioned directions kept, so the preconditioner
// may change from one iteration to the next (a relaxation whose sweeps
// are not a fixed linear map still works). One cycle of at most
// `dimension` iterations from x = 0, no restart: inside a Newton
// iteration an inexact solve is all that is wanted (Dembo, Eisenstat &
// Steihaug 1982), and the next Newton iteration restarts it anyway.
// Modified Gram–Schmidt, Givens rotations for the least-squares problem.
class Fgmres {
 public:
  // out = A·in (and out = P·in for the preconditioner), vectors of size n.
  using LinearMap = std::function<void(const std::vector<double>& in,
                                       std::vector<double>& out)>;

  // REQUIRES: n >= 1, dimension >= 1.
  Fgmres(int64_t n, int dimension);

  // x with ‖b − A·x‖ <= tolerance·‖b‖, or the best of `dimension`
  // iterations; x = 0 when b = 0.
  KrylovReport Solve(const LinearMap& a, const LinearMap& preconditioner,
                     const std::vector<double>& b, double tolerance,
                     std::vector<double>& x);

  // Bytes held by the Krylov basis and its preconditioned twin.
  size_t MemoryBytes() const;

 private:
  int64_t n_;
  int dimension_;
  std::vector<std::vector<double>> v_, z_;
  std::vector<double> w_;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_FGMRES_H_
