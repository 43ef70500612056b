#ifndef DYNDERIV_SOLVER_FLOW_FLUX_SCHEME_H_
#define DYNDERIV_SOLVER_FLOW_FLUX_SCHEME_H_

namespace dynderiv::flow {

// The inviscid discretization, chosen by numerics.scheme / .limiter.
//
// "nnd": the NND scheme of Zhang & Zhuang (Acta Aerodynamica Sinica 9(4),
// 1991, "Non-oscillatory, containing no free parameters, and dissipative"),
// in its variable-reconstruction form: primitive variables reconstructed to
// the face with minmod-limited slopes, then Steger–Warming flux-vector
// splitting F⁺(W_L) + F⁻(W_R). (The flux-reconstruction form limits the split
// fluxes instead; on moving curvilinear grids it needs four split-flux
// evaluations per face against two, for the same order and the same minmod
// switch to first order at extrema.)
// "roe": Roe's flux with MUSCL reconstruction of the primitive variables,
// van Albada's limiter by default, and Harten's entropy fix.
struct SchemeOptions {
  enum class Flux { kStegerWarming, kRoe };
  // kNone: unlimited (κ = −1) reconstruction, for smooth flows and for
  // verifying the order of accuracy.
  enum class Limiter { kMinmod, kVanAlbada, kNone };
  Flux flux = Flux::kStegerWarming;
  Limiter limiter = Limiter::kMinmod;
  // Harten's δ for Roe's scheme, as a fraction of the spectral radius;
  // 0: none. (The case default is in spec/case_defaults.cc.)
  double entropy_fix = 0.0;
  // Whether the fix also widens the entropy and shear waves Θ. Euler: yes
  // (round 1's scheme); viscous models: no, the acoustic waves only, so the
  // fix does not add to the boundary layer's viscosity where Θ → 0.
  bool fix_linear_waves = true;
  // Roe only: Rusanov's flux blended in on the faces along a shock that
  // ShockSensor finds (Quirk's hybrid, 1994), against the carbuncle of
  // strong bow shocks. (The case default, true with Roe, is in
  // spec/case_defaults.cc.)
  bool carbuncle_fix = false;
  // False: first-order (piecewise-constant) reconstruction.
  bool second_order = true;
};

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_FLUX_SCHEME_H_
