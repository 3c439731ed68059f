# TEST DATA: the Mariner scaled to twice its length (same nondimensional coefficients, same
# 15 kt service speed, so L/u1 doubles). Used by tests/validation/test_mixed_sizes.cpp.
# Mariner-type study ship, linear 3-DOF (surge, sway, yaw) model of
# J. J. Uhrin III, "Sampled Data Adaptive Digital Computer Control of Surface
# Ship Maneuvers", NPS thesis, June 1976.
# "seed line N" = 1-based line N of the thesis OCR text
# ../shared/seed/000_735e46ebc51399fd.txt. Sources and sign reasoning: README.md.
#
# The hull equations used by the model (x_g = 0, seed line 337; prime units):
#   (m - Yvdot) v' - Yrdot r'  = Yv v + (Yr - m u) r + Ydelta delta
#   (Iz - Nrdot) r' - Nvdot v' = Nv v + Nr r + Ndelta delta
#   (m - Xudot) u'             = Xu (u - u0) + Xdelta delta
# v positive to starboard, r positive bow-to-starboard, delta in rad,
# delta > 0 = trailing edge to port (the thesis: "negative rudder as being
# right rudder", seed lines 798-800).

name: mariner_uhrin1976
model: linear_3dof            # hull model type name in the plugin registry
description: "Mariner-type study ship (Uhrin 1976, NPS), linear 3-DOF surge/sway/yaw model, Table II-2 particulars and Table II-3 coefficients at u1 = 15 kt"
geometry: double_mariner.urdf        # path relative to this file
normalisation:
  convention: "SNAME prime system: forces/(0.5 rho U^2 L^2), moments/(0.5 rho U^2 L^3), m' = m/(0.5 rho L^3); time T = t U/L"
  length_ft: 1055.6             # Table II-2, seed line 309 (also Terms table, seed line 79)
  speed_kt: 15.0               # operating point u1 = 1.0 (15 kt), seed line 345
  time_scale_s: 41.6953       # LUC = L/u1 as the code uses it: seed lines 6121, 6241, 2968 (K'g text uses 1.689 ft/s/kt, seed 391/397)
coefficients:                  # Table II-3, SNAME equation form (see digest 2.1/2.2); all nondimensional (prime)
  Xudot_minus_m: -0.0085       # (X_udot - m),  MXUD,  seed line 320; code A33 = +0.0085 (seed 6093, 6112; FEA 2961)
  Xu: -0.0012                  # X_u,           XU,    seed line 321; code B33 = -XU = +0.0012 (seed 6113; FEA 2962)
  Xdelta: 0.0                  # X_delta,       XDELR, seed line 335; code KC1 = XDELR = 0.0 (seed 6095, 6116; FEA 2967)
  Yv: -0.01243                 # Y_v,           YV,    seed line 322; code B11 = -YV = +0.01243 (seed 6094, 6105; FEA 2954)
  Yvdot_minus_m: -0.015        # (Y_vdot - m),  MYVD,  seed line 323; code A11 = MYVD = +0.015 (seed 6093, 6104; FEA 2953)
  Yr_minus_mu: -0.0051         # (Y_r - m u),   MYR,   seed line 324; code B21 = MYR = +0.0051 (seed 6093, 6107; FEA 2956)
  Yrdot: -0.00027              # Y_rdot,        YRD,   seed line 325 (label OCR-garbled); code A21 = -YRD = +0.00027 (seed 6094, 6106; FEA 2955)
  Ydelta: 0.0027               # Y_delta,       YDELR, seed line 326 (+0.0027); DSL CONST YDELR = -0.0027 (seed 6095) enters as KA1 = -YDELR = +0.0027 (seed 6114; FEA XKA 2963)
  Nv: -0.00351                 # N_v,           NV,    seed line 327; code B12 = -NV = +0.00351 (seed 6092, 6109; FEA 2958)
  Nvdot: -0.000197             # N_vdot,        NVD,   seed line 328 (OCR label "N_v"); code A12 = -NVD = +0.000197 (FEA 2957; DSL "A12=-NV" seed 6108 is a slip)
  Nr: -0.00227                 # N_r,           NR,    seed line 329 (label OCR-garbled); code B22 = -NR = +0.00227 (seed 6092, 6111; FEA 2960)
  Nrdot_minus_Iz: -0.00068     # (N_rdot - I_z), IZNRD, seed line 330; code A22 = IZNRD = +0.00068 (seed 6093, 6110; FEA 2959)
  Ndelta: -0.00126             # N_delta,       NDELR, seed line 331; code KB1 = NDELR = -0.00126 (seed 6095, 6115; FEA XKB 2964)
  u0: 1.0                      # speed where thrust balances resistance: constant surge term NC = -Xu*u0 (seed 142, 6102-6103; FEA XNC = 0.0012, 2965)
