// MMG standard method: hull forces and 3-DOF motion equations (Yasukawa & Yoshimura 2015,
// J. Mar. Sci. Technol. 20:37-52). Data and equations: ../shared/data/mmg-kvlcc2.md
// ("the digest"), sections "Conventions", "Motion equations", "Hull forces".
//
// Framework-independent numerical core: only Eigen and the standard library.
// Conventions: midship origin, x forward, y to starboard, z down; r > 0 turns the bow
// to starboard; v_m is the sway velocity at midship. All inputs and outputs in SI
// (m, s, kg, N, N m, rad). Defaults are the KVLCC2 L7 model (digest table).
#pragma once
#include <Eigen/Dense>

namespace helmsman {
namespace mmg {

struct HullParams {
  double L = 7.00;       // length between perpendiculars L_pp [m]
  double B = 1.27;       // breadth [m] (documentation only; not in the force model)
  double d = 0.46;       // draught [m]
  double volume = 3.27;  // displacement volume nabla [m^3]
  double rho = 1025.0;   // water density [kg/m^3]
  double x_G = 0.25;     // longitudinal centre of gravity, forward of midship [m]
  // Nondimensional added masses: masses / ((1/2) rho L^2 d), J_z / ((1/2) rho L^4 d).
  double m_x_p = 0.022, m_y_p = 0.223, J_z_p = 0.011;
  // Yaw moment of inertia about G [kg m^2]; <= 0 means the digest default m (0.25 L)^2.
  double I_zG = -1.0;
  // Surge: X_H' = -R_0' + X_vv' v'^2 + X_vr' v' r' + X_rr' r'^2 + X_vvvv' v'^4
  double R0_p = 0.022;
  double X_vv_p = -0.040, X_vr_p = 0.002, X_rr_p = 0.011, X_vvvv_p = 0.771;
  // Sway: Y_H' = Y_v' v' + Y_r' r' + Y_vvv' v'^3 + Y_vvr' v'^2 r' + Y_vrr' v' r'^2 + Y_rrr' r'^3
  double Y_v_p = -0.315, Y_r_p = 0.083, Y_vvv_p = -1.607, Y_vvr_p = 0.379, Y_vrr_p = -0.391, Y_rrr_p = 0.008;
  // Yaw: N_H' with the same monomials as Y_H'
  double N_v_p = -0.137, N_r_p = -0.049, N_vvv_p = -0.030, N_vvr_p = -0.294, N_vrr_p = 0.055,
         N_rrr_p = -0.013;
};

// Dimensional masses [kg] and inertias [kg m^2] derived from HullParams.
struct HullMasses {
  double m;     // ship mass m = rho * volume
  double m_x;   // surge added mass m_x = m_x' (1/2) rho L^2 d
  double m_y;   // sway added mass  m_y = m_y' (1/2) rho L^2 d
  double J_z;   // yaw added inertia J_z = J_z' (1/2) rho L^4 d
  double I_zG;  // yaw inertia about G: params.I_zG, or m (0.25 L)^2 if not set (> 0)
};
HullMasses Masses(const HullParams& p);

// Hull forces in SI: X_H, Y_H [N], N_H [N m] about midship.
struct HullForcesResult {
  double X_H = 0.0, Y_H = 0.0, N_H = 0.0;
};

// X_H = (1/2) rho L d U^2 X_H'(v', r'), Y_H likewise, N_H = (1/2) rho L^2 d U^2 N_H',
// with U = sqrt(u^2 + v_m^2), v' = v_m / U, r' = r L / U (digest "Hull forces").
// Returns zeros at U == 0 (the polynomial times U^2 then vanishes except the r^3/U-type
// terms, which the prime system does not define there).
HullForcesResult HullForces(const HullParams& p, double u, double v_m, double r);

// Analytic Jacobian of (X_H, Y_H, N_H) with respect to (u, v_m, r):
// J(i, j) = d F_i / d x_j, F = (X_H, Y_H, N_H), x = (u, v_m, r). Zero matrix at U == 0.
// Derivation (README.md "Jacobian"): each term c v'^a r'^b U^2 = c L^b v^a r^b U^(2-a-b).
Eigen::Matrix3d HullForcesJacobian(const HullParams& p, double u, double v_m, double r);

// Mass matrix M of the motion equations (digest "Motion equations"), SI:
//   [ m + m_x   0          0                       ]   [du/dt  ]
//   [ 0         m + m_y    x_G m                   ] * [dv_m/dt]
//   [ 0         x_G m      I_zG + x_G^2 m + J_z    ]   [dr/dt  ]
Eigen::Matrix3d MassMatrix(const HullParams& p);

// Solves the 3-DOF motion equations of the digest for (du/dt, dv_m/dt, dr/dt):
//   (m + m_x) du/dt - (m + m_y) v_m r - x_G m r^2          = X_total
//   (m + m_y) dv_m/dt + (m + m_x) u r + x_G m dr/dt         = Y_total
//   (I_zG + x_G^2 m + J_z) dr/dt + x_G m (dv_m/dt + u r)    = N_total
// X_total = X_H + X_R + X_P, Y_total = Y_H + Y_R, N_total = N_H + N_R (moments about midship).
Eigen::Vector3d Accelerations(const HullParams& p, double u, double v_m, double r, double X_total,
                              double Y_total, double N_total);

}  // namespace mmg
}  // namespace helmsman
