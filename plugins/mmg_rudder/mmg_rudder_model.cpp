// MMG rudder forces and steering machine; see mmg_rudder_model.hpp and README.md.
#include "mmg_rudder_model.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman {
namespace mmg {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Everything after u_R: v_R, U_R, alpha_R, F_N, X_R, Y_R, N_R (digest "Rudder").
RudderForcesResult Finish(const RudderParams& p, double u, double v_m, double r, double delta, double u_R) {
  RudderForcesResult f;
  f.u_R = u_R;
  const double U = std::sqrt(u * u + v_m * v_m);
  const double beta = std::atan2(-v_m, u);  // 0 at U == 0
  // U beta_R = U beta - l_R' r L (beta_R = beta - l_R' r', r' = r L / U)
  const double U_beta_R = U * beta - p.l_R_p * r * p.L;
  f.beta_R = U > 0.0 ? U_beta_R / U : 0.0;
  const double gamma_R = U_beta_R > 0.0 ? p.gamma_R_pos : p.gamma_R_neg;
  // v_R = U gamma_R beta_R
  f.v_R = gamma_R * U_beta_R;
  // U_R = sqrt(u_R^2 + v_R^2)
  f.U_R = std::sqrt(f.u_R * f.u_R + f.v_R * f.v_R);
  // alpha_R = delta - atan(v_R / u_R); at u_R == 0 the limit +-pi/2 (0 if v_R == 0 too)
  const double inflow =
      f.u_R != 0.0 ? std::atan(f.v_R / f.u_R) : (f.v_R > 0.0 ? 0.5 * kPi : (f.v_R < 0.0 ? -0.5 * kPi : 0.0));
  f.alpha_R = delta - inflow;
  // F_N = (1/2) rho A_R U_R^2 f_alpha sin(alpha_R)
  f.F_N = 0.5 * p.rho * p.A_R * f.U_R * f.U_R * p.f_alpha * std::sin(f.alpha_R);
  // X_R = -(1 - t_R) F_N sin(delta); Y_R = -(1 + a_H) F_N cos(delta);
  // N_R = -(x_R + a_H x_H) F_N cos(delta), x_R = x_R' L, x_H = x_H' L
  f.X_R = -(1.0 - p.t_R) * f.F_N * std::sin(delta);
  f.Y_R = -(1.0 + p.a_H) * f.F_N * std::cos(delta);
  f.N_R = -(p.x_R_p * p.L + p.a_H * p.x_H_p * p.L) * f.F_N * std::cos(delta);
  return f;
}

}  // namespace

RudderForcesResult RudderForces(const RudderParams& p, double u, double v_m, double r, double delta_rad,
                                double w_P, double J_P, double K_T) {
  const double eta = p.D_P / p.H_R;
  const double u_P = u * (1.0 - w_P);
  // s = sqrt(1 + 8 K_T / (pi J_P^2)); 1 for J_P == 0 (propeller stopped, header)
  double s = 1.0;
  if (J_P != 0.0) s = std::sqrt(std::max(0.0, 1.0 + 8.0 * K_T / (kPi * J_P * J_P)));
  // u_R = epsilon u_P sqrt(eta {1 + kappa (s - 1)}^2 + (1 - eta))
  const double race = 1.0 + p.kappa * (s - 1.0);
  const double u_R = p.epsilon * u_P * std::sqrt(eta * race * race + (1.0 - eta));
  return Finish(p, u, v_m, r, delta_rad, u_R);
}

RudderForcesResult RudderForcesFromRps(const RudderParams& p, double u, double v_m, double r,
                                       double delta_rad, double w_P, double n_P, double K_T) {
  const double eta = p.D_P / p.H_R;
  const double u_P = u * (1.0 - w_P);
  const double sgn = u_P < 0.0 ? -1.0 : 1.0;
  const double nD = n_P * p.D_P;
  // u_P s = sgn(u_P) sqrt(u_P^2 + 8 K_T (n D)^2 / pi)  (s as in RudderForces)
  const double uPs = sgn * std::sqrt(std::max(0.0, u_P * u_P + 8.0 * K_T * nD * nD / kPi));
  // u_P {1 + kappa (s - 1)} = (1 - kappa) u_P + kappa u_P s
  const double a = (1.0 - p.kappa) * u_P + p.kappa * uPs;
  const double u_R = p.epsilon * sgn * std::sqrt(eta * a * a + (1.0 - eta) * u_P * u_P);
  return Finish(p, u, v_m, r, delta_rad, u_R);
}

double SteeringRate(double delta, double delta_cmd, double rate_max, double stop, double T_R) {
  const double cmd = std::clamp(delta_cmd, -stop, stop);
  return std::clamp((cmd - delta) / T_R, -rate_max, rate_max);
}

}  // namespace mmg
}  // namespace helmsman
