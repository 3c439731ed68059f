# FEA (seed lines 2938-3246; guidance digest 7.2): the cost-function program of the approach-phase
# heading optimisation, as a scenario. Program #5's approach (A at (5, 0), B at (0, 0.4) on A's
# starboard side, same heading, B's speed from SPDCTR(ADX, U01 = 1.0, U02 = 1.5) used
# algebraically), integrated as the Fortran did: RKLDEQ (Runge-Kutta-Gill, rk_gill) with
# DT = 0.04 from T = 0 to 20, and EVERYTHING evaluated from the current RK entry: SLOPES
# interaction per stage, HDGRAS/autopilot per stage, SPDCTR per stage ("no one-pass lags",
# calibration digest section 2). Gains: Table III-1 OUTPUT (seed line 858), VFBG free (NV = 4).
# The cost OBJ = int_0^20 T (10 |DD - ADY| + |D2 rad|) dT is configs/optimize/fea_approach.yaml.
scenario: fea_approach
description: "FEA: approach phase, Table III-1 gains, RK-Gill dt 0.04, T 0-20, SLOPES per stage"
time:
  integrator: rk_gill      # RKLDEQ (seed 3930-4160)
  dt_T: 0.04               # DT = 0.04 (seed 2942)
  t_end_T: 20.0            # IF (T.GT.20.0) GO TO 7
  record_every: 1
vessels:
  - name: A                # supply ship: Y(1..6), U01 = 1.0, rudder 0
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 5.00, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: constant_speed
  - name: B                # control ship: Y(7..11), Y(14) = D2D
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.00, y_L: 0.40, psi_deg: 0.0, u: 1.50}
    actuators:
      - type: rudder_servo
      - type: direct_speed   # CDDOT2 = SPDCTR(ADX,U01,U02) in YDOT(10), YDOT(11) (seed 3125-3131)
    sensors:
      - type: range_bearing  # CALL RBMEAS (N = 1, RD = 1.0)
        target: A
interactions:
  - type: interaction_slopes   # TRANS + SLOPES at every derivative evaluation of FE
    reference: A
    other: B
    evaluate: per_stage
    grid: coded
    interpolation: legacy
    apply_to: control
guidance:
  - type: hdgras_autopilot     # HDGRAS + autopilot at every RK entry
    vessel: B
    period_T: 0.04
    sensor: range_bearing
    side: 1                    # IS = 1
    DD: 0.20                   # DD = 0.2
    schedule: fixed
    evaluate: per_stage
    fixed_set: approach
    gains:
      fixed: {RSENS: 1.86642, WTSENS: 2.3869, RGN: 23.4185, VFBG: 4.35162}   # Table III-1 (seed 858)
  - type: ras_speed
    vessel: B
    period_T: 0.04
    law: spdctr
    reference: A
    SPD01: 1.0
    SPD02: 1.50
    evaluate: per_stage        # algebraic in the derivatives
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
