# High-speed container ship of Son and Nomoto (1982), L = 175 m: nonlinear 4-DOF (surge, sway,
# roll, yaw) model exactly as coded in cybergalactic/MSS CRAFT/SHIP/models/container.m
# (commit 23c307eba645e3ccce3d88007ed4036a0c6e1034). Every number: README.md here and
# plugins/container_4dof/README.md. The numerical core is plugins/container_4dof
# (helmsman::container4dof::Params holds the same values as defaults); plugins/container_4dof
# reads this file (Hull container_4dof, Actuator container_4dof_shaft).
#
# Units: "prime" = nondimensional in the 1/2 rho system of container.m (forces / (1/2 rho U^2
# L^2), moments / (1/2 rho U^2 L^3), masses / (1/2 rho L^3), inertias / (1/2 rho L^5),
# lengths / L), with the instantaneous speed U = sqrt(u^2 + v^2).
# Rudder sign as in MSS: delta > 0 turns the ship to STARBOARD (the opposite of the Helmsman
# thesis convention used by hulls/container_son_nomoto; plugins/container_4dof negates it at its
# boundary, so the Helmsman rudder_deg command keeps its sign: positive turns to port).
name: container_4dof
model: container_4dof
description: "Son & Nomoto (1982) container ship, L = 175 m: nonlinear 4-DOF surge-sway-roll-yaw model (MSS container.m)"

conventions:
  source: "cybergalactic/MSS CRAFT/SHIP/models/container.m @ 23c307eb"
  state_order: [u, v, r, x, y, psi, p, phi, delta, n]   # m/s, m/s, rad/s, m, m, rad, rad/s, rad, rad, rpm
  inputs: [delta_c, n_c]                                # rad, rpm
  rudder_positive: starboard_turn                       # delta > 0 -> r > 0 (MSS)
  axes: "x forward, y starboard, z down; psi clockwise from north; phi > 0 = starboard down"
  speed_normalisation: instantaneous                    # U = sqrt(u^2 + v^2)

normalisation:               # Helmsman's reference length and speed (helmsman/units.hpp), in SI
  convention: "SI data; Helmsman u1 = the service speed 7.0 m/s quoted by MSS SIMcontainer.m, T = t u1 / L"
  length_m: 175.0            # L (container.m)
  speed_m_s: 7.0             # service speed (SIMcontainer.m); the straight-run equilibrium at
                             # 70 rpm is 7.3296 m/s, so 7.0 m/s needs 66.85 rpm (found by
                             # helmsman manoeuvre for the steady approach)

equipment:                   # what a vessel of this hull carries unless its scenario lists actuators
  actuators:
    - {type: steering_machine}       # rudder_deg -> rudder_rad: 10 deg stops, 5 deg/s, T_R = 1 s (container.m)
    - {type: container_4dof_shaft}   # shaft_rpm command -> shaft_rpm signal (container.m's Tm law)
  approach_command: {name: shaft_rpm, guess: 70.0}

steering:
  stops_deg: 10          # delta_max (deg)
  rate_deg_s: 5          # Ddelta_max (deg/s)
  time_constant_s: 1.0   # container.m: delta_dot = delta_c - delta (1/s), clipped to +-rate

shaft:
  max_rpm: 160           # n_max (rpm); n_c clipped to +-160
  # Tm = Tm_coeff / n (s) if n > Tm_n_switch (n in rev/s), else Tm_low; n_dot = (n_c - n) * 60 / Tm (rpm/s)
  Tm_coeff: 5.65         # s * rev/s
  Tm_n_switch: 0.3       # rev/s (= 18 rpm)
  Tm_low: 18.83          # s

dimensions:
  L: 175.0               # m, length (normalisation length)
  B: 25.40               # m, beam (not used in the equations)
  dF: 8.00               # m, draft fore (not used)
  dA: 9.00               # m, draft aft (not used)
  d: 8.50                # m, mean draft (not used)
  nabla: 21222.0         # m^3, displaced volume
  KM: 10.39              # m, keel to metacentre (not used)
  KB: 4.6154             # m, keel to centre of buoyancy (not used)
  GM: 0.3                # m, metacentric height (container.m: GM = 0.3/L prime)
  g: 9.81                # m/s^2 (mssConstants)
  rho: 1025.0            # kg/m^3 (mssConstants; cancels in W and T)

mass:
  m: 0.00792             # prime, ship mass (= rho nabla / (1/2 rho L^3))
  mx: 0.000238           # prime, surge added mass
  my: 0.007049           # prime, sway added mass (MSS 2001-07-20: was 0.000238)
  Ix: 0.0000176          # prime, roll moment of inertia
  Jx: 0.0000034          # prime, roll added inertia
  Iz: 0.000456           # prime, yaw moment of inertia
  Jz: 0.000419           # prime, yaw added inertia
  alphay: 0.05           # prime (/L), x of the sway added-mass centre
  lx: 0.0313             # prime (/L), z of the surge added-mass centre
  ly: 0.0313             # prime (/L), z of the sway added-mass centre
  xG: 0.0                # prime (/L), centre of gravity (declared, not used)

surge:                   # prime; X = Xuu u^2 + (1-t) T + Xvr v r + Xvv v^2 + Xrr r^2 + Xphiphi phi^2 + cRX FN sin(delta) + (m+my) v r
  Xuu: -0.0004226
  Xvr: -0.00311
  Xrr: 0.00020
  Xphiphi: -0.00020
  Xvv: -0.00386

sway:                    # prime; Y = sum of the terms + (1+aH) FN cos(delta) - (m+mx) u r
  Yv: -0.0116
  Yr: 0.00242
  Yp: 0.0
  Yphi: -0.000063
  Yvvv: -0.109
  Yrrr: 0.00177
  Yvvr: 0.0214
  Yvrr: -0.0405
  Yvvphi: 0.04605
  Yvphiphi: 0.00304
  Yrrphi: 0.009325
  Yrphiphi: -0.001368

roll:                    # prime; K = sum of the terms - (1+aH) zR FN cos(delta) + mx lx u r - W GM phi
  Kv: 0.0003026
  Kr: -0.000063
  Kp: -0.0000075
  Kphi: -0.000021
  Kvvv: 0.002843
  Krrr: -0.0000462
  Kvvr: -0.000588
  Kvrr: 0.0010565
  Kvvphi: -0.0012012
  Kvphiphi: -0.0000793
  Krrphi: -0.000243
  Krphiphi: 0.00003569

yaw:                     # prime; N = sum of the terms + (xR + aH xH) FN cos(delta)
  Nv: -0.0038545
  Nr: -0.00222
  Np: 0.000213
  Nphi: -0.0001424
  Nvvv: 0.001492
  Nrrr: -0.00229
  Nvvr: -0.0424
  Nvrr: 0.00156
  Nvvphi: -0.019058
  Nvphiphi: -0.0053766
  Nrrphi: -0.0038592
  Nrphiphi: 0.0024195

propeller:
  D: 6.533               # m, propeller diameter
  t: 0.175               # -, thrust deduction
  wp: 0.184              # -, wake fraction
  tau: 1.09              # -, wake increase in turns: uP = u ((1-wp) + tau ((v + xp r)^2 + cpv v + cpr r))
  xp: -0.526             # prime (/L), propeller x-position
  cpv: 0.0               # -, wake term in v'
  cpr: 0.0               # -, wake term in r'
  KT0: 0.527             # -, KT = KT0 + KT1 J (inline in container.m)
  KT1: -0.455            # -

rudder:
  AR: 33.0376            # m^2, rudder area
  Delta: 1.8219          # -, rudder aspect ratio
  CN_num: 6.13           # -, normal-force slope CN_num Delta / (Delta + CN_den) (inline in container.m)
  CN_den: 2.25           # -
  kk: 0.631              # -, kappa: uR = uP epsilon sqrt(1 + 8 kk KT / (pi J^2))
  epsilon: 0.921         # -, rudder/propeller wake ratio
  ga: 0.088              # -, gamma: vR = ga v + cRr r + cRrrr r^3 + cRrrv r^2 v
  cRr: -0.156            # -
  cRrrr: -0.275          # -
  cRrrv: 1.96            # -
  cRX: 0.71              # -, factor on FN sin(delta) in X
  aH: 0.237              # -, rudder-to-hull force interaction
  xR: -0.5               # prime (/L), rudder x-position
  xH: -0.48              # prime (/L), x of the hull-induced rudder force
  zR: 0.033              # prime (/L), z of the rudder force (roll arm)
