# KVLCC2 model L7 (1 : 45.714), MMG standard method data.
# Source: H. Yasukawa and Y. Yoshimura (2015), "Introduction of MMG standard method for
# ship maneuvering predictions", J. Mar. Sci. Technol. 20:37-52, doi 10.1007/s00773-014-0293-y,
# as transcribed in the project digest ../shared/data/mmg-kvlcc2.md (path relative to the
# repository root). Every value below is the digest's; see README.md for notes.
# SI units: m, kg, s, rad/s, rev/s; angles in the steering block in deg as named.
# Primed (_p) coefficients are nondimensional: forces / (0.5 rho L d U^2),
# moments / (0.5 rho L^2 d U^2), masses / (0.5 rho L^2 d), J_z / (0.5 rho L^4 d).
# Conventions: midship origin, x forward, y starboard, z down; r > 0 and the paper's delta > 0
# turn the ship to starboard; U = sqrt(u^2 + v_m^2) (instantaneous). Helmsman's rudder_deg
# command and rudder_rad signal keep the SNAME sign (positive turns to port): mmg_rudder
# takes delta = -rudder_rad.
# Code: plugins/mmg_hull, plugins/mmg_propeller, plugins/mmg_rudder (numerical cores).

name: kvlcc2_l7
model: mmg_3dof              # plugins/mmg_hull; components: mmg_propeller, mmg_rudder, steering_machine
description: "KVLCC2 tanker model L7 (L = 7 m), MMG standard method (Yasukawa & Yoshimura 2015)"
normalisation:               # Helmsman's reference length and speed (helmsman/units.hpp), in SI
  convention: "SI data; Helmsman u1 = the approach speed U_0, T = t U_0 / L"
  length_m: 7.00             # L_pp [m]
  speed_m_s: 1.179           # approach speed U_0 [m/s] (Fn 0.142; 15.5 kn at full scale)
scale: 45.714                # full ship / model length ratio [-] (full scale: hulls/kvlcc2_full)

hull:
  L: 7.00                    # length between perpendiculars L_pp [m]
  B: 1.27                    # breadth [m]
  d: 0.46                    # draught [m]
  volume: 3.27               # displacement volume [m^3]  (mass m = rho * volume = 3351.75 kg)
  C_b: 0.810                 # block coefficient [-] (documentation only)
  x_G: 0.25                  # centre of gravity forward of midship [m]
  rho: 1025.0                # water density [kg/m^3]
  m_x_p: 0.022               # surge added mass m_x' [-]
  m_y_p: 0.223               # sway added mass m_y' [-]
  J_z_p: 0.011               # yaw added inertia J_z' [-]
  I_zG: 10264.734375         # yaw inertia about G = m (0.25 L)^2 [kg m^2]
  R0_p: 0.022                # straight-run resistance coefficient R_0' [-]
  X_vv_p: -0.040             # [-]
  X_vr_p: 0.002              # [-]
  X_rr_p: 0.011              # [-]
  X_vvvv_p: 0.771            # [-]
  Y_v_p: -0.315              # [-]
  Y_r_p: 0.083               # [-]
  Y_vvv_p: -1.607            # [-]
  Y_vvr_p: 0.379             # [-]
  Y_vrr_p: -0.391            # [-]
  Y_rrr_p: 0.008             # [-]
  N_v_p: -0.137              # [-]
  N_r_p: -0.049              # [-]
  N_vvv_p: -0.030            # [-]
  N_vvr_p: -0.294            # [-]
  N_vrr_p: 0.055             # [-]
  N_rrr_p: -0.013            # [-]

propeller:
  D_P: 0.216                 # propeller diameter [m]
  t_P: 0.220                 # thrust deduction factor [-]
  w_P0: 0.40                 # straight-run wake fraction [-]
  x_P_p: -0.48               # propeller position x_P / L [-]  (NOT -0.65 / -0.69)
  k0: 0.2931                 # K_T = k0 + k1 J + k2 J^2 [-]
  k1: -0.2753                # [-]
  k2: -0.1385                # [-]  (NOT -0.1359)
  C1: 2.0                    # wake-change coefficient C_1 [-]
  C2_pos: 1.6                # C_2 for beta_P > 0 [-]
  C2_neg: 1.1                # C_2 for beta_P <= 0 [-]  (the wake model is asymmetric)
  # The approach propeller speed is not data: `helmsman manoeuvre` finds the rps that holds
  # the straight run steady at U_0 (11.85 rps; README.md section 4). Open codes' 17.95 rps
  # does not balance with these data.

rudder:
  A_R: 0.0539                # rudder area [m^2]
  H_R: 0.345                 # rudder span [m]
  t_R: 0.387                 # steering resistance deduction factor [-]
  a_H: 0.312                 # rudder force increase factor [-]
  x_H_p: -0.464              # x_H / L [-]
  x_R_p: -0.500              # x_R / L [-]
  l_R_p: -0.710              # l_R / L [-]
  epsilon: 1.09              # wake ratio (1 - w_R) / (1 - w_P) [-]
  kappa: 0.50                # propeller-race coefficient [-]
  f_alpha: 2.747             # rudder lift gradient coefficient [-] (per rad)
  gamma_R_pos: 0.640         # flow straightening coefficient, beta_R > 0 [-]
  gamma_R_neg: 0.395         # flow straightening coefficient, beta_R <= 0 [-]

steering:                    # plugins/steering_machine
  stops_deg: 35.0            # rudder stops +- [deg]
  rate_deg_s: 15.68          # rudder rate [deg/s] (model scale; 2.32 deg/s full scale)
  time_constant_s: 0.15      # final approach of the gear [s] (not in the paper: a constant-rate
                             # gear that settles without chattering; 1 deg of the 35 deg swing)

equipment:                   # what a vessel of this hull carries unless its scenario lists actuators
  actuators:
    - {type: steering_machine}   # rudder_deg command -> rudder_rad signal
    - {type: mmg_propeller}      # propeller_rps command -> X_P, and the wake signals of the rudder
    - {type: mmg_rudder}         # rudder_rad + propeller signals -> X_R, Y_R, N_R
  approach_command: {name: propeller_rps, guess: 10.0}   # trimmed for a steady approach at U_0
