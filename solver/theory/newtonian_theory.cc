#include "solver/theory/newtonian_theory.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver/numerics/gauss_legendre.h"

namespace dynderiv::theory {
namespace {

struct Loads {
  double cn = 0.0, cm = 0.0;
};

// The quadrature nodes along the meridian: three-point Gauss–Legendre on
// each of 200 equal arcs. They are the same for every azimuth and every
// perturbed flow, so they are found once (AtArc searches the contour, and
// calling it per azimuth made this a fifth of a submission's resolve time).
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
Loads Integrate(const std::vector<ArcNode>& nodes, double cp_max, double alpha,
                double q, const ReferenceFrame& f) {
  constexpr int kAround = 256;
  const double lref = f.length;
  const Eigen::Vector3d wind(std::cos(alpha), 0.0, std::sin(alpha));
  // ω in body axes: nose-up is +y (ŷ × (−x̂) = +ẑ), per unit time Lref/V∞.
  const Eigen::Vector3d omega(0.0, q / lref, 0.0);
  const Eigen::Vector3d centre(f.moment_x, 0.0, 0.0);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const double dphi = 2.0 * std::numbers::pi / kAround;
  for (int m = 0; m < kAround; ++m) {
    const double phi = (m + 0.5) * dphi;
    const double sn = std::sin(phi), cs = std::cos(phi);
    for (const ArcNode& node : nodes) {
      const geometry::MeridianPoint& p = node.point;
      const Eigen::Vector3d x(p.x, p.r * sn, p.r * cs);
      const Eigen::Vector3d n(p.normal_x, p.normal_r * sn, p.normal_r * cs);
      const Eigen::Vector3d relative = wind - omega.cross(x - centre);
      const double impact = -relative.dot(n);
      const double cp = impact > 0.0 ? cp_max * impact * impact : 0.0;
      const Eigen::Vector3d df = -cp * n * p.r * dphi;
      const Eigen::Vector3d dm = (x - centre).cross(df);
      force += node.weight * df;
      moment += node.weight * dm;
    }
  }
  return {force.z() / f.area, moment.y() / (f.area * lref)};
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
