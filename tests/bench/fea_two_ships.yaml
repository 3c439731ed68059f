# Benchmark scenario of tools/bench/bench_rk4 (case fea_two_ships): the FEA approach
# (configs/uhrin1976/fea_approach.yaml, Table III-1 gains) with every parameter the hand-written
# loop of bench_rk4.cpp hard-codes stated explicitly: two linear Mariners, rudder servos
# (stops 30 deg, error limit 7 deg, rate 2 deg/s), A at constant speed, B's speed from SPDCTR at
# every stage (direct_speed), B's range_bearing sensor (D = 1 L on both ships), SLOPES
# (coded grid, legacy interpolation) at every stage on B only, HDGRAS + autopilot at every stage
# with the fixed approach gains, the collision monitor; RK-Gill dt 0.04, T 0-20 (500 steps).
# Its final state must agree with the hand-written loop's to 1e-9: change both together.
scenario: bench_fea_two_ships
description: "Benchmark: FEA approach, two Mariners, SLOPES + HDGRAS + SPDCTR per stage, RK-Gill, 500 steps"
time:
  integrator: rk_gill
  dt_T: 0.04
  t_end_T: 20.0
  record_every: 1
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 5.00, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - {type: rudder_servo, stops_deg: 30.0, error_limit_deg: 7.0, max_rate_deg_s: 2.0, gain_form: code, initial_deg: 0.0}
      - {type: constant_speed, speed: 1.0}
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.00, y_L: 0.40, psi_deg: 0.0, u: 1.50}
    actuators:
      - {type: rudder_servo, stops_deg: 30.0, error_limit_deg: 7.0, max_rate_deg_s: 2.0, gain_form: code, initial_deg: 0.0}
      - type: direct_speed
    sensors:
      - {type: range_bearing, target: A, spacing_L: 1.0, target_spacing_L: 1.0}
interactions:
  - {type: interaction_slopes, reference: A, other: B, evaluate: per_stage, grid: coded, interpolation: legacy,
     apply_to: control}
guidance:
  - type: hdgras_autopilot
    vessel: B
    period_T: 0.04
    sensor: range_bearing
    side: 1
    DD: 0.20
    RD: 1.0
    rudder_limit_deg: 30.0
    schedule: fixed
    evaluate: per_stage
    fixed_set: approach
    gains:
      fixed: {RSENS: 1.86642, WTSENS: 2.3869, RGN: 23.4185, VFBG: 4.35162}
  - {type: ras_speed, vessel: B, period_T: 0.04, law: spdctr, reference: A, SPD01: 1.0, SPD02: 1.50, evaluate: per_stage}
monitors:
  - type: collision_warning
