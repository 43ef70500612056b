#ifndef DYNDERIV_TESTS_SUPPORT_SYNTHETIC_HISTORY_H_
#define DYNDERIV_TESTS_SUPPORT_SYNTHETIC_HISTORY_H_

#include <cstdint>

#include "solver/ident/derivative.h"
#include "solver/ident/forced_problem.h"
#include "solver/ident/time_history.h"

namespace dynderiv::testing {

// A forced history from Etkin's linear model with known derivatives, plus the
// imperfections identification must survive. The motion is
// x(t*) = x0 + xm·sin(k·t*); responses C = C0 + static·Δx + rate·ẋ (+ ...).
struct ForcedSignal {
  ident::ForcedMotion motion = ident::ForcedMotion::kPitch;
  double k = 0.2;
  double mean_deg = 2.0;
  double amplitude_deg = 1.0;
  double cm0 = 0.01, cm_static = -0.5, cm_rate = -5.0;
  double cn0 = 0.05, cn_static = 2.0, cn_rate = 1.5;
  int cycles = 6;
  int samples_per_cycle = 100;
  // Random perturbation of each interior sample time, fraction of the step.
  double jitter = 0.0;
  // Gaussian noise on CN and Cm, fraction of each one's fundamental amplitude.
  double noise = 0.0;
  // Second harmonic, fraction of the fundamental amplitude.
  double second_harmonic = 0.0;
  // Decaying start-up transient: amplitude (fraction of the fundamental) and
  // time constant (cycles).
  double transient = 0.0;
  double transient_cycles = 0.5;
  uint32_t seed = 12345;
};

ident::TimeHistory MakeForcedHistory(const ForcedSignal& s);

// The exact response of I*·θ'' + c*·θ' = Cm0 + Cmα·θ + Cd·θ' released from
// θ0 with rate θ'0, with optional noise on θ (fraction of |θ0 − θ_eq|).
struct FreeSignal {
  double inertia = 20.0;
  double damping = 0.5;
  double cm_alpha = -2.0;
  double cm_damping = -3.0;  // Cmq + Cmα̇
  double cm0 = 0.0;
  double theta0_deg = 5.0;
  double rate0 = 0.0;
  double duration = 150.0;
  int samples = 1500;
  double jitter = 0.0;
  double noise = 0.0;
  uint32_t seed = 777;
};

ident::TimeHistory MakeFreeHistory(const FreeSignal& s);

// Cmα that makes the free response critically damped for the other fields.
double CriticalCmAlpha(const FreeSignal& s);

// The derivative `name` identified by `method`, or nullptr.
const ident::IdentifiedDerivative* FindDerivative(
    const ident::IdentificationResult& result, const std::string& name,
    const std::string& method);

}  // namespace dynderiv::testing

#endif  // DYNDERIV_TESTS_SUPPORT_SYNTHETIC_HISTORY_H_
