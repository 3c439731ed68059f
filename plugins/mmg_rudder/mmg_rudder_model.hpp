// MMG standard method: rudder forces and a rate-limited steering machine (Yasukawa &
// Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52). Data and equations:
// ../shared/data/mmg-kvlcc2.md ("the digest"), sections "Conventions" and "Rudder".
// Framework-independent: only the standard library.
//
// SI throughout (m, s, kg, N, N m, rad; n_P in rev/s). Defaults are the KVLCC2 L7 model.
// Sign: delta > 0 turns the ship to starboard (N_R > 0, Y_R < 0 at straight run);
// checked in test/test_mmg_rudder_model.cpp. Valid range of the method: u >= 0, n_P >= 0.
#pragma once

namespace helmsman {
namespace mmg {

struct RudderParams {
  double A_R = 0.0539;         // rudder area (movable part) [m^2]
  double H_R = 0.345;          // rudder span [m]
  double D_P = 0.216;          // propeller diameter, for eta = D_P / H_R [m]
  double t_R = 0.387;          // steering resistance deduction factor [-]
  double a_H = 0.312;          // rudder force increase factor [-]
  double x_H_p = -0.464;       // position of the additional lateral force x_H / L [-]
  double x_R_p = -0.500;       // rudder position x_R / L [-]
  double l_R_p = -0.710;       // effective longitudinal rudder position l_R / L [-]
  double epsilon = 1.09;       // wake ratio (1 - w_R) / (1 - w_P) [-]
  double kappa = 0.50;         // propeller-race coefficient kappa [-]
  double f_alpha = 2.747;      // rudder lift gradient coefficient [-] (per rad)
  double gamma_R_pos = 0.640;  // flow straightening coefficient for beta_R > 0 [-]
  double gamma_R_neg = 0.395;  // flow straightening coefficient for beta_R <= 0 [-]
  double rho = 1025.0;         // water density [kg/m^3]
  double L = 7.00;             // ship length L_pp [m]
};

struct RudderForcesResult {
  double u_R = 0.0;             // longitudinal inflow velocity at the rudder [m/s]
  double v_R = 0.0;             // lateral inflow velocity at the rudder [m/s]
  double U_R = 0.0;             // resultant inflow speed sqrt(u_R^2 + v_R^2) [m/s]
  double beta_R = 0.0;          // effective inflow angle beta - l_R' r' [rad] (0 at U == 0)
  double alpha_R = 0.0;         // effective rudder angle delta - atan(v_R / u_R) [rad]
  double F_N = 0.0;             // rudder normal force [N]
  double X_R = 0.0, Y_R = 0.0;  // rudder-induced forces [N]
  double N_R = 0.0;             // rudder-induced yaw moment about midship [N m]
};

// Digest section "Rudder":
//   u_P = u (1 - w_P),  eta = D_P / H_R
//   u_R = epsilon u_P sqrt( eta {1 + kappa (sqrt(1 + 8 K_T / (pi J_P^2)) - 1)}^2 + (1 - eta) )
//   beta = atan2(-v_m, u), beta_R = beta - l_R' r', r' = r L / U
//   v_R = U gamma_R beta_R = gamma_R (U beta - l_R' r L)   (finite at U == 0)
//   alpha_R = delta - atan(v_R / u_R),  U_R = sqrt(u_R^2 + v_R^2)
//   F_N = (1/2) rho A_R U_R^2 f_alpha sin(alpha_R)
//   X_R = -(1 - t_R) F_N sin(delta),  Y_R = -(1 + a_H) F_N cos(delta),
//   N_R = -(x_R + a_H x_H) F_N cos(delta),  x_R = x_R' L, x_H = x_H' L.
// J_P == 0 is read as "propeller stopped" (what PropellerState reports for n_P == 0):
// the square root sqrt(1 + 8 K_T / (pi J_P^2)) is then taken as 1 (no race acceleration,
// T = 0). Its J_P -> 0 limit at fixed u, n_P -> infinity, is unbounded, so no finite
// value would be right; for a J-free form valid down to u = 0 use RudderForcesFromRps.
// The radicand 1 + 8 K_T/(pi J^2) is clamped at 0 (only reachable for K_T < 0, never
// for the KVLCC2 K_T(J)). w_P, J_P, K_T: from PropellerState.
RudderForcesResult RudderForces(const RudderParams& p, double u, double v_m, double r, double delta_rad,
                                double w_P, double J_P, double K_T);

// The same model with the race term written without J_P, using
//   u_P^2 * 8 K_T / (pi J_P^2) = 8 K_T (n_P D_P)^2 / pi   (J_P = u_P / (n_P D_P)):
//   u_R = epsilon sgn(u_P) sqrt( eta [(1 - kappa) u_P + kappa sgn(u_P)
//                                      sqrt(u_P^2 + 8 K_T (n_P D_P)^2 / pi)]^2 + (1 - eta) u_P^2 )
// with sgn(0) = +1. Identical to RudderForces for J_P != 0; at n_P == 0 it gives
// u_R = epsilon u_P as RudderForces does; and it stays valid at u = 0 with n_P > 0
// (bollard pull: u_R = epsilon sqrt(eta) kappa sqrt(8 K_T/pi) n_P D_P).
RudderForcesResult RudderForcesFromRps(const RudderParams& p, double u, double v_m, double r,
                                       double delta_rad, double w_P, double n_P, double K_T);

// Steering machine: d(delta)/dt of a rate-limited first-order servo,
//   delta_c = clamp(delta_cmd, -stop, +stop)
//   d(delta)/dt = clamp((delta_c - delta) / T_R, -rate_max, +rate_max).
// With a small T_R this is the constant-rate rudder of the MMG standard manoeuvres (the
// rudder moves at rate_max until it is within rate_max * T_R of the command, then settles
// exponentially with time constant T_R) without the chattering of a pure bang-bang law.
// Angles in one unit (rad or deg), rate_max in that unit per second, T_R in seconds > 0.
// Explicit integrators need a step below ~T_R (Euler is stable for dt < 2 T_R).
double SteeringRate(double delta, double delta_cmd, double rate_max, double stop, double T_R = 0.05);

}  // namespace mmg
}  // namespace helmsman
