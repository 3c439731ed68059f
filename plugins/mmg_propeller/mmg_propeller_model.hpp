// MMG standard method: propeller thrust (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol.
// 20:37-52). Data and equations: ../shared/data/mmg-kvlcc2.md ("the digest"), section
// "Propeller". Framework-independent: only the standard library.
//
// SI throughout (m, s, kg, N, rad; n_P in rev/s). Defaults are the KVLCC2 L7 model.
// Valid range of the method: u >= 0, n_P >= 0 (ahead). Other finite inputs give finite
// numbers (no NaN) but are outside the data's range.
#pragma once

namespace helmsman {
namespace mmg {

struct PropellerParams {
  double D_P = 0.216;    // propeller diameter [m]
  double t_P = 0.220;    // thrust deduction factor [-]
  double w_P0 = 0.40;    // wake fraction at propeller position in straight run [-]
  double x_P_p = -0.48;  // longitudinal propeller position x_P / L [-] (NOT -0.65/-0.69)
  double k0 = 0.2931, k1 = -0.2753, k2 = -0.1385;  // K_T(J) = k0 + k1 J + k2 J^2 [-]
  double C1 = 2.0;                                 // wake-change coefficient C_1 [-]
  double C2_pos = 1.6;                             // C_2 for beta_P > 0 [-]
  double C2_neg = 1.1;                             // C_2 for beta_P <= 0 [-]
  double rho = 1025.0;                             // water density [kg/m^3]
  double L = 7.00;                                 // ship length L_pp, for r' = r L / U [m]
};

struct PropellerStateResult {
  double beta_P = 0.0;  // geometric inflow angle at the propeller, beta - x_P' r' [rad]
  double w_P = 0.0;     // effective wake fraction in manoeuvring [-]
  double J_P = 0.0;     // advance ratio u (1 - w_P) / (n_P D_P) [-]; 0 when n_P == 0
  double K_T = 0.0;     // thrust coefficient k0 + k1 J + k2 J^2 [-]; 0 when n_P == 0
  double T = 0.0;       // thrust rho n_P^2 D_P^4 K_T [N]
  double X_P = 0.0;     // surge force (1 - t_P) T [N]
};

// beta   = atan2(-v_m, u),  U = sqrt(u^2 + v_m^2),  r' = r L / U
// beta_P = beta - x_P' r'                                (0 when U == 0)
// 1 - w_P = (1 - w_P0) [1 + (1 - exp(-C_1 |beta_P|)) (C_2 - 1)],
//           C_2 = C2_pos if beta_P > 0 else C2_neg
// J_P = u (1 - w_P) / (n_P D_P),  K_T = k0 + k1 J_P + k2 J_P^2
// T = rho n_P^2 D_P^4 K_T,  X_P = (1 - t_P) T             (digest "Propeller")
// n_P == 0: J_P is undefined; the propeller makes no thrust, and the result reports
// J_P = 0, K_T = 0, T = X_P = 0 (beta_P and w_P are still computed).
PropellerStateResult PropellerState(const PropellerParams& p, double u, double v_m, double r, double n_P);

}  // namespace mmg
}  // namespace helmsman
