// MMG propeller thrust; see mmg_propeller_model.hpp and README.md.
#include "mmg_propeller_model.hpp"

#include <cmath>

namespace helmsman {
namespace mmg {

PropellerStateResult PropellerState(const PropellerParams& p, double u, double v_m, double r, double n_P) {
  PropellerStateResult s;
  const double U = std::sqrt(u * u + v_m * v_m);
  // beta = atan2(-v_m, u); r' = r L / U; beta_P = beta - x_P' r' (0 at U == 0, where the
  // prime system is undefined).
  if (U > 0.0) {
    const double beta = std::atan2(-v_m, u);
    const double r_p = r * p.L / U;
    s.beta_P = beta - p.x_P_p * r_p;
  }
  // 1 - w_P = (1 - w_P0) [1 + (1 - exp(-C1 |beta_P|)) (C2 - 1)]
  const double C2 = s.beta_P > 0.0 ? p.C2_pos : p.C2_neg;
  const double one_minus_wP =
      (1.0 - p.w_P0) * (1.0 + (1.0 - std::exp(-p.C1 * std::fabs(s.beta_P))) * (C2 - 1.0));
  s.w_P = 1.0 - one_minus_wP;
  if (n_P == 0.0) return s;  // no thrust; J_P = K_T = T = X_P = 0 (header)
  // J_P = u (1 - w_P) / (n_P D_P); K_T = k0 + k1 J + k2 J^2
  s.J_P = u * one_minus_wP / (n_P * p.D_P);
  s.K_T = p.k0 + p.k1 * s.J_P + p.k2 * s.J_P * s.J_P;
  // T = rho n^2 D^4 K_T, evaluated as rho D^2 [k0 (n D)^2 + k1 (n D) u_P + k2 u_P^2]
  // with u_P = u (1 - w_P): the same number, but without the division by n_P, so it
  // stays finite (-> rho D^2 k2 u_P^2) even when J_P overflows for a tiny n_P.
  const double nD = n_P * p.D_P, u_P = u * one_minus_wP;
  s.T = p.rho * p.D_P * p.D_P * (p.k0 * nD * nD + p.k1 * nD * u_P + p.k2 * u_P * u_P);
  // X_P = (1 - t_P) T
  s.X_P = (1.0 - p.t_P) * s.T;
  return s;
}

}  // namespace mmg
}  // namespace helmsman
