#ifndef DYNDERIV_SOLVER_FLOW_EULER_FLUX_H_
#define DYNDERIV_SOLVER_FLOW_EULER_FLUX_H_

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/flow/ideal_gas.h"

// Inviscid numerical fluxes through a moving face, per unit area. Inline:
// they are the innermost loop of the solver.
namespace dynderiv::flow {

// A face: unit normal, area, and the normal speed of the grid v_g·n̂. The
// fluxes see the relative contravariant velocity Θ = u·n̂ − v_g·n̂.
struct FaceFrame {
  double nx = 0.0, ny = 0.0, nz = 0.0;
  double grid_speed = 0.0;
};

// F·n̂ of the Euler equations on a moving face (ALE form):
// (ρΘ, ρuΘ + p n̂, ρEΘ + p u·n̂).
inline void PhysicalFlux(const IdealGas& gas, const Primitive& w,
                         const FaceFrame& f, double* flux) {
  const double un = w[1] * f.nx + w[2] * f.ny + w[3] * f.nz;
  const double theta = un - f.grid_speed;
  const double kinetic = 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  const double energy = w[4] / (gas.gamma - 1.0) + w[0] * kinetic;
  const double mass = w[0] * theta;
  flux[0] = mass;
  flux[1] = mass * w[1] + w[4] * f.nx;
  flux[2] = mass * w[2] + w[4] * f.ny;
  flux[3] = mass * w[3] + w[4] * f.nz;
  flux[4] = energy * theta + w[4] * un;
}

// Steger–Warming flux-vector splitting (Steger & Warming, J. Comput. Phys.
// 40, 1981) on a moving face: the static splitting formula with the
// eigenvalues Θ, Θ ± a of the relative motion (the eigenvectors do not
// change). sign = +1 gives F⁺, −1 gives F⁻; F⁺ + F⁻ = PhysicalFlux.
// Written for doubles and for Dual numbers (forward_derivative.h), which
// give the split flux's exact Jacobian (flux_jacobian.h).
template <typename T>
inline void StegerWarmingFluxOf(double g, const T* w, const FaceFrame& f,
                                double sign, T* flux) {
  using std::abs;
  using std::sqrt;
  const T c = sqrt(g * w[4] / w[0]);
  const T un = w[1] * f.nx + w[2] * f.ny + w[3] * f.nz;
  const T theta = un - f.grid_speed;
  auto split = [sign](const T& lambda) {
    return 0.5 * (lambda + sign * abs(lambda));
  };
  const T l1 = split(theta), l4 = split(theta + c), l5 = split(theta - c);
  const T s = w[0] / (2.0 * g);
  const T a = 2.0 * (g - 1.0) * l1 + l4 + l5;
  const T q2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
  const T cn = c * un;
  flux[0] = s * a;
  flux[1] = s * (a * w[1] + c * f.nx * (l4 - l5));
  flux[2] = s * (a * w[2] + c * f.ny * (l4 - l5));
  flux[3] = s * (a * w[3] + c * f.nz * (l4 - l5));
  // ½|u ± c n̂|² = ½q² ± c·u_n + ½c².
  flux[4] = s * ((g - 1.0) * l1 * q2 + l4 * (0.5 * q2 + cn + 0.5 * c * c) +
                 l5 * (0.5 * q2 - cn + 0.5 * c * c) +
                 (3.0 - g) * (l4 + l5) * c * c / (2.0 * (g - 1.0)));
}

inline void StegerWarmingFlux(const IdealGas& gas, const Primitive& w,
                              const FaceFrame& f, double sign, double* flux) {
  StegerWarmingFluxOf(gas.gamma, w.data(), f, sign, flux);
}

// |λ| of the waves Θ, Θ + a, Θ − a of the relative motion, each below
// δ = entropy_fix·(|Θ| + a) replaced by Harten's (λ² + δ²)/2δ (Harten,
// J. Comput. Phys. 49, 1983); with `linear_waves` false the entropy and
// shear waves Θ keep |Θ|, so a boundary layer, where Θ → 0, gets no
// dissipation from them (the fix is for the acoustic sonic points).
inline std::array<double, 3> HartenModuli(double theta, double c,
                                          double entropy_fix,
                                          bool linear_waves = true) {
  const double delta = entropy_fix * (std::abs(theta) + c);
  auto fix = [delta](double lambda) {
    const double a = std::abs(lambda);
    return a < delta ? 0.5 * (lambda * lambda + delta * delta) / delta : a;
  };
  return {linear_waves ? fix(theta) : std::abs(theta), fix(theta + c),
          fix(theta - c)};
}

// The state Roe's dissipation is linearized about: density, velocity,
// q² = |u|², total enthalpy, sound speed and its square, u·n̂.
struct WaveState {
  double rho, u, v, w, q2, h, c, c2, un;
};

// |A|·ΔU of Roe's scheme: the jump `dw` in primitive variables (ρ, u, v,
// w, p) split into waves about `s`, each carried at its eigenvalue modulus
// (l1 for the entropy and shear waves, l4 and l5 for the acoustic ones).
// Shared by RoeFlux and the implicit operator's |A| (flux_jacobian.h).
inline void RoeDissipation(const WaveState& s, const FaceFrame& f, double l1,
                           double l4, double l5, const Primitive& dw,
                           double* d) {
  const double dr = dw[0], du = dw[1], dv = dw[2], dwz = dw[3], dp = dw[4];
  const double dun = du * f.nx + dv * f.ny + dwz * f.nz;
  const double a1 = l1 * (dr - dp / s.c2);
  const double a4 = l4 * (dp + s.rho * s.c * dun) / (2.0 * s.c2);
  const double a5 = l5 * (dp - s.rho * s.c * dun) / (2.0 * s.c2);
  // Shear waves: ρ̃ (Δu − Δu_n n̂), carried at λ1.
  const double sx = l1 * s.rho * (du - dun * f.nx);
  const double sy = l1 * s.rho * (dv - dun * f.ny);
  const double sz = l1 * s.rho * (dwz - dun * f.nz);
  d[0] = a1 + a4 + a5;
  d[1] = a1 * s.u + a4 * (s.u + s.c * f.nx) + a5 * (s.u - s.c * f.nx) + sx;
  d[2] = a1 * s.v + a4 * (s.v + s.c * f.ny) + a5 * (s.v - s.c * f.ny) + sy;
  d[3] = a1 * s.w + a4 * (s.w + s.c * f.nz) + a5 * (s.w - s.c * f.nz) + sz;
  d[4] = a1 * 0.5 * s.q2 + a4 * (s.h + s.c * s.un) + a5 * (s.h - s.c * s.un) +
         s.u * sx + s.v * sy + s.w * sz;
}

// Roe's average of two states (Roe, J. Comput. Phys. 43, 1981), with u·n̂
// taken on face f. Shared by RoeFlux and the implicit operator.
inline WaveState RoeAverage(const IdealGas& gas, const Primitive& wl,
                            const Primitive& wr, const FaceFrame& f) {
  const double g = gas.gamma;
  const double hl = g / (g - 1.0) * wl[4] / wl[0] +
                    0.5 * (wl[1] * wl[1] + wl[2] * wl[2] + wl[3] * wl[3]);
  const double hr = g / (g - 1.0) * wr[4] / wr[0] +
                    0.5 * (wr[1] * wr[1] + wr[2] * wr[2] + wr[3] * wr[3]);
  const double sl = std::sqrt(wl[0]), sr = std::sqrt(wr[0]);
  const double inv = 1.0 / (sl + sr);
  const double rho = sl * sr;
  const double u = (sl * wl[1] + sr * wr[1]) * inv;
  const double v = (sl * wl[2] + sr * wr[2]) * inv;
  const double w = (sl * wl[3] + sr * wr[3]) * inv;
  const double h = (sl * hl + sr * hr) * inv;
  const double q2 = u * u + v * v + w * w;
  const double c2 = std::max((g - 1.0) * (h - 0.5 * q2), 1e-300);
  const double c = std::sqrt(c2);
  const double un = u * f.nx + v * f.ny + w * f.nz;
  return {rho, u, v, w, q2, h, c, c2, un};
}

// Harten, Lax & van Leer's two-wave flux with Einfeldt's wave speeds
// (HLLE: Einfeldt, SIAM J. Numer. Anal. 25, 1988) on a moving face, the
// slowest and fastest of Θ ∓ a of either side and of Roe's average `s`.
// Positively conservative: it never makes ρ or p negative at CFL ≤ 1.
inline void HlleFlux(const IdealGas& gas, const Primitive& wl,
                     const Primitive& wr, const FaceFrame& f,
                     const WaveState& s, double* flux) {
  auto theta = [&f](const Primitive& w) {
    return w[1] * f.nx + w[2] * f.ny + w[3] * f.nz - f.grid_speed;
  };
  auto sound = [&gas](const Primitive& w) {
    return std::sqrt(std::max(gas.gamma * w[4] / w[0], 0.0));
  };
  const double rel = s.un - f.grid_speed;
  const double slow = std::min({theta(wl) - sound(wl), rel - s.c, 0.0});
  const double fast = std::max({theta(wr) + sound(wr), rel + s.c, 0.0});
  double fl[5], fr[5];
  PhysicalFlux(gas, wl, f, fl);
  PhysicalFlux(gas, wr, f, fr);
  const Conservative ql = gas.ToConservative(wl);
  const Conservative qr = gas.ToConservative(wr);
  const double inv = 1.0 / (fast - slow);
  for (int m = 0; m < 5; ++m) {
    flux[m] =
        (fast * fl[m] - slow * fr[m] + slow * fast * (qr[m] - ql[m])) * inv;
  }
}

// Rusanov's flux (Rusanov, USSR Comput. Math. Math. Phys. 1, 1962; the
// local Lax–Friedrichs flux) on a moving face: ½(F_L + F_R) − ½·S·(U_R −
// U_L), every wave carried at S = |Θ̃| + ã of the Roe average `s`. It has
// no carbuncle (each wave as dissipative as the fastest), and, unlike
// HLLE's, its one wave speed has no switch at a sonic point: blended into
// Roe's flux across the blunt cone's bow shock, HLLE's min/max wave
// estimates held Newton at 4.6 orders (its Krylov solves reduced the
// residual by 0.3 % in 30 vectors), Rusanov's converged 8 orders.
inline void RusanovFlux(const IdealGas& gas, const Primitive& wl,
                        const Primitive& wr, const FaceFrame& f,
                        const WaveState& s, double* flux) {
  double fl[5], fr[5];
  PhysicalFlux(gas, wl, f, fl);
  PhysicalFlux(gas, wr, f, fr);
  const Conservative ql = gas.ToConservative(wl);
  const Conservative qr = gas.ToConservative(wr);
  const double speed = std::abs(s.un - f.grid_speed) + s.c;
  for (int m = 0; m < 5; ++m) {
    flux[m] = 0.5 * (fl[m] + fr[m] - speed * (qr[m] - ql[m]));
  }
}

// Whether Roe's linearized Riemann problem between wl and wr has physical
// intermediate states: ρ > 0 on both sides of the contact and p > 0
// between the acoustic waves.
inline bool RoeStatesPositive(const Primitive& wl, const Primitive& wr,
                              const FaceFrame& f, const WaveState& s) {
  const double dp = wr[4] - wl[4];
  const double dun =
      (wr[1] - wl[1]) * f.nx + (wr[2] - wl[2]) * f.ny + (wr[3] - wl[3]) * f.nz;
  const double compression = s.rho * s.c * dun;
  const double pressure = wl[4] + 0.5 * (dp - compression);
  const double left = wl[0] + 0.5 * (dp - compression) / s.c2;
  const double right = wr[0] - 0.5 * (dp + compression) / s.c2;
  return pressure > 0.0 && left > 0.0 && right > 0.0;
}

// Roe's approximate Riemann solver (Roe, J. Comput. Phys. 43, 1981) on a
// moving face, with Harten's entropy fix (Harten, J. Comput. Phys. 49,
// 1983): |λ| below δ = entropy_fix·(|Θ̃| + ã) is replaced by (λ² + δ²)/2δ.
// Roe's linearization is not positively conservative (Einfeldt, Munz, Roe
// & Sjögreen, J. Comput. Phys. 92, 1991): in a strong expansion (two
// rarefactions, or the flow leaving a base wall as a run starts from the
// freestream) its intermediate states have ρ or p ≤ 0 and the update loses
// positivity at any CFL. Such a face takes the HLLE flux instead.
inline void RoeFlux(const IdealGas& gas, const Primitive& wl,
                    const Primitive& wr, const FaceFrame& f, double entropy_fix,
                    double* flux, bool fix_linear_waves = true) {
  const WaveState s = RoeAverage(gas, wl, wr, f);
  if (!RoeStatesPositive(wl, wr, f, s)) {
    HlleFlux(gas, wl, wr, f, s, flux);
    return;
  }
  double fl[5], fr[5];
  PhysicalFlux(gas, wl, f, fl);
  PhysicalFlux(gas, wr, f, fr);
  const auto [l1, l4, l5] =
      HartenModuli(s.un - f.grid_speed, s.c, entropy_fix, fix_linear_waves);

  const double dr = wr[0] - wl[0], dp = wr[4] - wl[4];
  const double du = wr[1] - wl[1], dv = wr[2] - wl[2], dw = wr[3] - wl[3];
  double d[5];
  RoeDissipation(s, f, l1, l4, l5, {dr, du, dv, dw, dp}, d);
  for (int m = 0; m < 5; ++m) flux[m] = 0.5 * (fl[m] + fr[m] - d[m]);
}

// Limiters as functions of the two one-sided differences: minmod (the NND
// scheme's) and van Albada's (smooth).
inline double Minmod(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return std::abs(a) < std::abs(b) ? a : b;
}

// Van Albada, van Leer & Roberts (Astron. Astrophys. 108, 1982), clipped to
// zero at extrema so that it stays TVD.
inline double VanAlbada(double a, double b) {
  const double ab = a * b;
  if (ab <= 0.0) return 0.0;
  return ab * (a + b) / (a * a + b * b);
}

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_EULER_FLUX_H_
