#ifndef DYNDERIV_SOLVER_GEOMETRY_FIN_SET_H_
#define DYNDERIV_SOLVER_GEOMETRY_FIN_SET_H_

#include <vector>

namespace dynderiv::geometry {

// Planar fins of zero thickness set evenly around a body of revolution,
// rectangular in planform (root chord = tip chord, no sweep), their roots
// on a cylindrical part of the body. Lengths in geometry units.
struct FinSet {
  int count = 0;       // 3, 4, 6 or 8
  bool cross = false;  // "×": turned by half the fins' spacing from "+"
  double chord = 0.0;
  double span = 0.0;             // from the body surface to the tip
  double trailing_edge_x = 0.0;  // of the root; at most the base's x

  double LeadingEdgeX() const { return trailing_edge_x - chord; }
};

// The roll angles of the fins, from +z (leeward at α > 0) towards +y,
// in [0, 2π): "+" puts a fin at 0, "×" the first at π/count.
std::vector<double> FinRollAngles(const FinSet& fins);

}  // namespace dynderiv::geometry

#endif  // DYNDERIV_SOLVER_GEOMETRY_FIN_SET_H_
