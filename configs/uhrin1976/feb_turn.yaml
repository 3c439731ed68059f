# FEB (seed lines 3249-3592; guidance digest 7.3): the cost-function program of the turn-phase
# heading optimisation, as a scenario. B alongside A (X01 = X02 = 0, Y02 = 0.2 on A's starboard
# side, IS = 1), B's rudder already at D2D0 = 8.7 deg (countering the suction), CDOT2 = 1.5 until
# the first SPDCTR call (1.0 in the dead zone); the reference ship A turns with D1DES = 5.0 deg for
# 4.0 <= T <= 5.0 through the same servo. RKLDEQ (rk_gill), DT = 0.04, T 0..20, everything per
# RK entry (SLOPES, HDGRAS/autopilot, SPDCTR). Gains: Table III-2 OUTPUT (seed line 944).
# The cost OBJ = int_0^20 |DD - ADY| dT is configs/optimize/feb_turn.yaml.
scenario: feb_turn
description: "FEB: turn phase alongside, Table III-2 gains, A's rudder 5 deg at T 4-5, RK-Gill dt 0.04"
time:
  integrator: rk_gill
  dt_T: 0.04
  t_end_T: 20.0
  record_every: 1
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.00, y_L: 0.0, psi_deg: 0.0, u: 1.0}     # Y(4) = U01 = 1.0
    actuators:
      - type: rudder_servo     # D1D = Y(12): YDOT(12) = XKG*DLTBE1*XLUC (seed 3435)
      - type: constant_speed
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.00, y_L: 0.20, psi_deg: 0.0, u: 1.50}   # Y(11) = 0.2; CDOT2 = 1.5
    actuators:
      - type: rudder_servo
        initial_deg: 8.70      # Y(14) = D2D = 8.7 (seed 3294)
      - type: direct_speed
    sensors:
      - type: range_bearing
        target: A
interactions:
  - type: interaction_slopes
    reference: A
    other: B
    evaluate: per_stage
    grid: coded
    interpolation: legacy
    apply_to: control
guidance:
  - type: hdgras_autopilot
    vessel: B
    period_T: 0.04
    sensor: range_bearing
    side: 1
    DD: 0.20
    schedule: fixed
    evaluate: per_stage
    fixed_set: turn
    gains:
      fixed: {RSENS: 1.99765, WTSENS: 0.7357, RGN: 49.9776, VFBG: 0.084028}   # Table III-2 (seed 944)
  - type: ras_speed
    vessel: B
    period_T: 0.04
    law: spdctr
    reference: A
    SPD01: 1.0
    SPD02: 1.50
    evaluate: per_stage
events:
  - type: command_pulse        # D1DES = 5.0 for 4.0 <= T <= 5.0 (seed 3432)
    vessel: A
    command: rudder_deg
    value: 5.0
    from_T: 4.0
    to_T: 5.000000001        # command_pulse is from_T <= T < to_T; FEB tests T.LE.5.0
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
