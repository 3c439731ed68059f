// The MMG ship data sections of a hull file (hull:, propeller:, rudder:, steering:), read into
// the numerical cores' parameter structs. The hull model reads every section when the hull
// file loads, so that a misspelt or missing value is reported at once whatever components a
// scenario uses; the propeller and rudder components read their own section again.
#pragma once
#include "helmsman/config.hpp"
#include "mmg_propeller_model.hpp"
#include "mmg_rudder_model.hpp"

namespace helmsman::mmg {

inline PropellerParams ReadPropeller(const ConfigNode& c, double L, double rho) {
  PropellerParams p;
  p.D_P = c.Number("D_P", 1e-6, 1e3);
  p.t_P = c.Number("t_P", 0.0, 1.0);
  p.w_P0 = c.Number("w_P0", 0.0, 1.0);
  p.x_P_p = c.Number("x_P_p", -1.0, 1.0);
  p.k0 = c.Number("k0", -10.0, 10.0);
  p.k1 = c.Number("k1", -10.0, 10.0);
  p.k2 = c.Number("k2", -10.0, 10.0);
  p.C1 = c.Number("C1", 2.0, 0.0, 100.0);
  p.C2_pos = c.Number("C2_pos", 1.6, 0.0, 100.0);
  p.C2_neg = c.Number("C2_neg", 1.1, 0.0, 100.0);
  p.rho = rho;
  p.L = L;
  return p;
}

inline RudderParams ReadRudder(const ConfigNode& c, double L, double rho, double D_P) {
  RudderParams p;
  p.A_R = c.Number("A_R", 1e-9, 1e4);
  p.H_R = c.Number("H_R", 1e-6, 1e3);
  p.D_P = D_P;
  p.t_R = c.Number("t_R", 0.0, 1.0);
  p.a_H = c.Number("a_H", -1.0, 10.0);
  p.x_H_p = c.Number("x_H_p", -1.0, 1.0);
  p.x_R_p = c.Number("x_R_p", -1.0, 1.0);
  p.l_R_p = c.Number("l_R_p", -10.0, 10.0);
  p.epsilon = c.Number("epsilon", 0.0, 10.0);
  p.kappa = c.Number("kappa", 0.0, 10.0);
  p.f_alpha = c.Number("f_alpha", 0.0, 100.0);
  p.gamma_R_pos = c.Number("gamma_R_pos", 0.0, 10.0);
  p.gamma_R_neg = c.Number("gamma_R_neg", 0.0, 10.0);
  p.rho = rho;
  p.L = L;
  return p;
}

inline void ReadSteering(const ConfigNode& c) {
  c.Number("stops_deg", 1e-6, 90.0);
  c.Number("rate_deg_s", 1e-9, 1e6);
  c.Number("time_constant_s", 0.05, 1e-9, 1e6);
}

}  // namespace helmsman::mmg
