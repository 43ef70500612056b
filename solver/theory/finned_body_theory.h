#ifndef DYNDERIV_SOLVER_THEORY_FINNED_BODY_THEORY_H_
#define DYNDERIV_SOLVER_THEORY_FINNED_BODY_THEORY_H_

#include <string>

#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/fin_set.h"
#include "solver/theory/estimate.h"

namespace dynderiv::theory {

// The fins' slender-body interference factors (Pitts, Nielsen & Kaattari,
// NACA Report 1307, 1957, eqs. for slender configurations): the lift of
// the panels in the presence of the body, K_W(B), and carried over onto the
// body, K_B(W), each over the lift of the panels joined into a wing alone,
// as functions of τ = body radius / (body radius + span). K_W(B) + K_B(W) =
// (1 + τ)², the slender wing-body's lift less the body's own.
struct InterferenceFactors {
  double wing_in_body = 0.0;  // K_W(B)
  double body_by_wing = 0.0;  // K_B(W)
};
InterferenceFactors SlenderBodyInterference(double tau);

// A rectangular wing's normal-force slope per radian on its planform, by
// linear supersonic theory with the tip Mach cones, (4/β)(1 − 1/(2βA)), and
// its centre of pressure behind the leading edge in chords: the tip cones
// take half the two-dimensional load off triangles whose load centres lie
// at 2/3 of the chord. REQUIRES: βA >= 1 (the cones do not cross).
struct RectangularWing {
  double cn_alpha = 0.0;
  double centre_of_pressure = 0.0;
};
RectangularWing RectangularWingTheory(double mach, double aspect_ratio);

// A swept or tapered panel pair's normal-force slope per radian on its
// planform and its centre of pressure. With supersonic leading edges
// (β·cot Λ > 1) Ackeret's 4/β less the rectangular wing's tip-cone loss
// taken at the tip chord (half the two-dimensional load off a triangle
// c_t × c_t/β at each tip): exact for a rectangle, an engineering
// approximation otherwise, since the cones of a swept tip differ. With
// subsonic leading edges slender-wing theory's πA/2 (Jones, NACA Report
// 835, 1946). Both loaded at the planform's centroid.
struct PanelWing {
  double cn_alpha = 0.0;
  double centre_of_pressure_x = 0.0;
  std::string note;  // which of the two, for the estimate's notes
};
PanelWing SweptPanelTheory(const geometry::FinSet& fins, double mach);

// The finned body's estimate: slender-body theory for the body
// (SlenderBodyEstimate) plus the fins as wings of the panels joined
// (RectangularWingTheory, else SweptPanelTheory), in the body's presence by the
// interference factors, their N panels worth N/4 planar pairs in pitch at any
// roll (Σ cos²φ = N/2). The fins' rate derivatives are quasi-steady: the panels
// at the arm l from the moment centre see the angle q·l/V, so CNq = CNα·l/Lref
// and Cmq = −CNα·(l/Lref)²; their Cmα̇ (the panels' unsteady lag) is neglected,
// which linear theory makes small beside Cmq for panels without a
// lifting surface ahead. Theory key "slender_body_fins".
TheoryEstimate FinnedBodyEstimate(const geometry::BodyOfRevolution& body,
                                  const geometry::FinSet& fins, double mach,
                                  const ReferenceFrame& frame);

}  // namespace dynderiv::theory

#endif  // DYNDERIV_SOLVER_THEORY_FINNED_BODY_THEORY_H_
