#ifndef DYNDERIV_SOLVER_FLOW_IDEAL_GAS_H_
#define DYNDERIV_SOLVER_FLOW_IDEAL_GAS_H_

#include <array>
#include <cmath>

namespace dynderiv::flow {

// Conservative variables (ρ, ρu, ρv, ρw, ρE) and primitive ones
// (ρ, u, v, w, p) of the 3-D Euler equations.
using Conservative = std::array<double, 5>;
using Primitive = std::array<double, 5>;

// Nondimensionalization (everywhere in the flow solver): lengths by Lref,
// velocities by V∞, density by ρ∞, so the freestream has ρ = 1, |V| = 1,
// p = 1/(γ M∞²), a = 1/M∞, time is t* = t·V∞/Lref, and a pressure
// coefficient is Cp = 2(p − p∞).
struct IdealGas {
  // Air's ratio of specific heats: a property of the gas model, which a
  // case sets from flow.gamma (its default is in spec/case_defaults.cc).
  double gamma = 1.4;

  double Pressure(const double* u) const {
    const double kinetic =
        0.5 * (u[1] * u[1] + u[2] * u[2] + u[3] * u[3]) / u[0];
    return (gamma - 1.0) * (u[4] - kinetic);
  }
  Primitive ToPrimitive(const double* u) const {
    const double inv = 1.0 / u[0];
    return {u[0], u[1] * inv, u[2] * inv, u[3] * inv, Pressure(u)};
  }
  Conservative ToConservative(const Primitive& w) const {
    return {w[0], w[0] * w[1], w[0] * w[2], w[0] * w[3],
            w[4] / (gamma - 1.0) +
                0.5 * w[0] * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3])};
  }
  double SoundSpeed(const Primitive& w) const {
    return std::sqrt(gamma * w[4] / w[0]);
  }
};

// The freestream of Mach M at angle of attack α and sideslip β (radians) in
// inertial axes: x downstream along the body axis at α = β = 0, z up, the
// flow coming from below at α > 0 (so the body's normal force is along +z).
inline Primitive FreestreamState(double mach, double gamma, double alpha,
                                 double beta) {
  return {1.0, std::cos(alpha) * std::cos(beta), std::sin(beta),
          std::sin(alpha) * std::cos(beta), 1.0 / (gamma * mach * mach)};
}

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_IDEAL_GAS_H_
