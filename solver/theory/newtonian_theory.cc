#include "solver/theory/newtonian_theory.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace dynderiv::theory {
namespace {

struct Loads {
  double cn = 0.0, cm = 0.0;
};

// The quadrature nodes along the meridian: three-point Gauss–Legendre on
// each of 200 equal arcs. They are the same for every azimuth and every
// perturbed flow, so they are found once (AtArc searches the contour, and
// calling it per azimuth doubled the time to resolve a body case).
struct ArcNode {
  geometry::MeridianPoint point;
  double weight = 0.0;
};

std::vector<ArcNode> ArcNodes(const geometry::BodyOfRevolution& body) {
  constexpr int kPieces = 200;
  static constexpr double kNodes[3] = {-0.7745966692414834, 0.0,
                                       0.7745966692414834};
  static constexpr double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double h = body.ArcLength() / kPieces;
  std::vector<ArcNode> nodes;
  nodes.reserve(3 * kPieces);
  for (int piece = 0; piece < kPieces; ++piece) {
    const double mid = (piece + 0.5) * h;
    for (int g = 0; g < 3; ++g) {
      nodes.push_back(
          {body.AtArc(mid + 0.5 * h * kNodes[g]), 0.5 * h * kWeights[g]});
    }
  }
  return nodes;
}

// CN and Cm (per Sref, Lref) in body axes for a freestream of unit speed at
// angle of attack `alpha` and a pitch rate q (nondimensional by Lref, V∞).
// The flow is symmetric about the pitch plane, so the azimuths φ and 2π − φ
// carry the same normal force and pitching moment: half the circle, doubled.
// Written in scalars for the two components wanted: every submission
// resolves this, and sanitized or unoptimized builds (the fuzzer) pay for
// each small-vector temporary.
Loads Integrate(const std::vector<ArcNode>& nodes, double cp_max, double alpha,
                double q, const ReferenceFrame& f) {
  constexpr int kAround = 256;
  const double lref = f.length;
  const double wind_x = std::cos(alpha), wind_z = std::sin(alpha);
  // ω = (0, q/Lref, 0) in body axes: nose-up is +y (ŷ × (−x̂) = +ẑ).
  const double omega = q / lref;
  double force_z = 0.0, moment_y = 0.0;
  const double dphi = 2.0 * std::numbers::pi / kAround;
  for (int m = 0; m < kAround / 2; ++m) {
    const double cs = std::cos((m + 0.5) * dphi);
    for (const ArcNode& node : nodes) {
      const geometry::MeridianPoint& p = node.point;
      // Arm from the moment centre and the outward normal; their y parts
      // drop out of both wanted components.
      const double dx = p.x - f.moment_x, dz = p.r * cs;
      const double nx = p.normal_x, nz = p.normal_r * cs;
      // Flow relative to the surface: wind − ω × arm.
      const double rel_x = wind_x - omega * dz, rel_z = wind_z + omega * dx;
      const double impact = -(rel_x * nx + rel_z * nz);
      if (impact <= 0.0) continue;  // shadowed: Newtonian cp = 0
      const double scale = -cp_max * impact * impact * p.r * dphi;
      const double df_x = scale * nx, df_z = scale * nz;
      force_z += node.weight * df_z;
      moment_y += node.weight * (dz * df_x - dx * df_z);
    }
  }
  return {2.0 * force_z / f.area, 2.0 * moment_y / (f.area * lref)};
}

}  // namespace

double StagnationPressureCoefficient(double mach, double gamma) {
  const double m2 = mach * mach;
  const double g = gamma;
  const double ratio =
      std::pow((g + 1.0) * (g + 1.0) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0)),
               g / (g - 1.0)) *
      (1.0 - g + 2.0 * g * m2) / (g + 1.0);
  return (ratio - 1.0) / (0.5 * g * m2);
}

TheoryEstimate NewtonianEstimate(const geometry::BodyOfRevolution& body,
                                 double mach, double gamma,
                                 const ReferenceFrame& frame) {
  const double cp_max = StagnationPressureCoefficient(mach, gamma);
  constexpr double kAlpha = 1e-3;  // radians
  constexpr double kRate = 1e-3;   // q·Lref/V∞
  const std::vector<ArcNode> nodes = ArcNodes(body);
  const Loads ap = Integrate(nodes, cp_max, kAlpha, 0.0, frame);
  const Loads am = Integrate(nodes, cp_max, -kAlpha, 0.0, frame);
  const Loads qp = Integrate(nodes, cp_max, 0.0, kRate, frame);
  const Loads qm = Integrate(nodes, cp_max, 0.0, -kRate, frame);
  TheoryEstimate e;
  e.theory = "newtonian";
  AddDerivative(e, "CN_alpha", (ap.cn - am.cn) / (2 * kAlpha), false);
  AddDerivative(e, "Cm_alpha", (ap.cm - am.cm) / (2 * kAlpha), false);
  AddDerivative(e, "CN_q", (qp.cn - qm.cn) / (2 * kRate), true);
  AddDerivative(e, "Cm_q", (qp.cm - qm.cm) / (2 * kRate), true);
  AddDerivative(e, "Cm_q_plus_alphadot", (qp.cm - qm.cm) / (2 * kRate), true);
  e.notes.push_back(
      "modified Newtonian theory: the hypersonic limit; Cm_alphadot = 0, "
      "surfaces parallel to the flow (cylinders) carry no first-order load");
  return e;
}

}  // namespace dynderiv::theory
