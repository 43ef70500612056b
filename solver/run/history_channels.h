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

}  // namespace dynderiv::run::channel

#endif  // DYNDERIV_SOLVER_RUN_HISTORY_CHANNELS_H_
