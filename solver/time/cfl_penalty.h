#ifndef DYNDERIV_SOLVER_TIME_CFL_PENALTY_H_
#define DYNDERIV_SOLVER_TIME_CFL_PENALTY_H_

#include <algorithm>

namespace dynderiv::time {

// The factor on a Newton iteration's switched-evolution-relaxation CFL
// (Mulder & van Leer 1985) that answers overshoots: halved after an
// iteration whose residual rose by more than kTolerance, given back 1.5 at
// a time, up to 1, after one that did not. SU2's adaptive CFL has the same
// shape (a factor down on a rise, a smaller one up on a fall).
//
// Why both ways, in steady solves and dual-time steps alike: judged by
// every rise with nothing given back, the halvings are a ratchet. The TMR
// plate's CFL went from 2000 to 3 on rises of 3–40 % that each pair of
// iterations still undid (4.2 orders in 500 iterations against 8 in 115),
// and the blunt cone's RANS free vibration sat at the CFL floor within a
// dozen iterations of a step, its residual creeping up, until its
// unconverged steps ran the motion away (docs/viscous_flow.md). A
// two-cycle that makes no progress still loses: 0.5 × 1.5 = 0.75 a pair,
// until the pseudo-time term damps it (the split ramp's 30 % cycle).
class CflPenalty {
 public:
  // A rise of less than this factor (a limiter chattering while the
  // residual still falls over each pair) is no overshoot.
  static constexpr double kTolerance = 1.1;

  // A new solve (a steady solve, or one physical step) starts unpenalized.
  void Reset() { factor_ = 1.0; }

  // `residual`: this iteration's; `previous`: the last one's.
  void Observe(double residual, double previous) {
    factor_ = residual > kTolerance * previous ? 0.5 * factor_
                                               : std::min(1.0, 1.5 * factor_);
  }

  double factor() const { return factor_; }

 private:
  double factor_ = 1.0;
};

}  // namespace dynderiv::time

#endif  // DYNDERIV_SOLVER_TIME_CFL_PENALTY_H_
