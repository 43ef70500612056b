#ifndef DYNDERIV_SOLVER_FLOW_LOOPING_FLIGHT_H_
#define DYNDERIV_SOLVER_FLOW_LOOPING_FLIGHT_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "solver/flow/flow_block.h"

namespace dynderiv::flow {

// Steady looping flight, the flow of the quasi-steady rotary derivative
// (Limache & Cliff, J. Aircraft 37(4), 2000): the body turns at a constant
// rate ω while its centre of mass moves on the circle that keeps the wind
// V∞ fixed in body axes, so the flow is steady in body axes. The frozen
// grid carries the grid velocity ω × r; velocities are those relative to
// the centre of mass, whose acceleration is a_cm = −ω × V∞. In body
// components the conservation laws then gain, per unit volume,
//   momentum  −ρ ω × u − ρ a_cm = −ρ ω × (u − V∞),
//   energy    −ρ u · a_cm       =  ρ u · (ω × V∞),
// both zero in the undisturbed stream, so the freestream stays a solution.
// Without them (round 1) the rotary case solved a rotating body in a
// straight wind, wrong by O(|u − V∞|/V∞) and 6 % off flap on a blunt cone.
struct LoopingFlight {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // body axes
  Eigen::Vector3d freestream_velocity = Eigen::Vector3d::Zero();

  // a_cm, the acceleration of the centre of mass.
  Eigen::Vector3d CentreAcceleration() const {
    return -angular_velocity.cross(freestream_velocity);
  }
};

// Subtracts the source terms above (times the cell volume) from the
// residual `r` of every interior cell, from the primitive variables `w`
// (FlowBlock::Cell indexing, five per cell), so that R = flux − V·S.
void AddLoopingFlightSource(const FlowBlock& block,
                            const std::vector<double>& w,
                            const LoopingFlight& looping,
                            std::vector<double>& r);

}  // namespace dynderiv::flow

#endif  // DYNDERIV_SOLVER_FLOW_LOOPING_FLIGHT_H_
