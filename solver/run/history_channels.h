#ifndef DYNDERIV_SOLVER_RUN_HISTORY_CHANNELS_H_
#define DYNDERIV_SOLVER_RUN_HISTORY_CHANNELS_H_

namespace dynderiv::run::channel {

// The channels of an unsteady run's history, one value per physical step
// (history.csv's columns, the store's channels, the web API's names). The
// identification reads alpha_deg, theta_deg, q, CN and Cm by these names.
inline constexpr char kAlphaDeg[] = "alpha_deg";  // instantaneous α, degrees
inline constexpr char kThetaDeg[] = "theta_deg";  // pitch attitude, degrees
inline constexpr char kQ[] = "q";                 // q·Lref/V∞
inline constexpr char kZ[] = "z";                 // plunge, Lref
inline constexpr char kCN[] = "CN";
inline constexpr char kCA[] = "CA";
inline constexpr char kCY[] = "CY";
inline constexpr char kCl[] = "Cl";
inline constexpr char kCm[] = "Cm";
inline constexpr char kCn[] = "Cn";
inline constexpr char kCL[] = "CL";
inline constexpr char kCD[] = "CD";
inline constexpr char kInnerIterations[] = "inner_iterations";
inline constexpr char kResidual[] = "residual";
inline constexpr char kResidualDrop[] = "residual_drop";  // orders
// 1 when the step's inner iterations met every test (the residual drop and
// the loads' Cauchy test), 0 when they stopped at the cap.
inline constexpr char kInnerConverged[] = "inner_converged";
// The loads' change over the last inner iterations, a fraction of their
// amplitude (the Cauchy test's measure; 0 when the test is off).
inline constexpr char kLoadChange[] = "load_change";
// R*(Uⁿ) of the step, the residual its drop is measured from (or from the
// largest of these over the last cycle).
inline constexpr char kInitialResidual[] = "initial_residual";
// Viscous models only: the friction part of CN, CA and Cm (in those
// coefficients already; the pressure part is the difference), and the
// largest y⁺ of the first cell over the walls.
inline constexpr char kCNFriction[] = "CN_friction";
inline constexpr char kCAFriction[] = "CA_friction";
inline constexpr char kCmFriction[] = "Cm_friction";
inline constexpr char kYPlusMax[] = "y_plus_max";
// Grids with a wake block only: the base wall's part of CN, CA and Cm (in
// those coefficients already; the forebody's part is the difference), and
// the base's area-weighted mean pressure as Cp and as p_b/p∞.
inline constexpr char kCNBase[] = "CN_base";
inline constexpr char kCABase[] = "CA_base";
inline constexpr char kCmBase[] = "Cm_base";
inline constexpr char kBaseCp[] = "base_cp";
inline constexpr char kBasePressureRatio[] = "base_pressure_ratio";

}  // namespace dynderiv::run::channel

#endif  // DYNDERIV_SOLVER_RUN_HISTORY_CHANNELS_H_
