# Benchmark scenario of tools/bench/bench_rk4: one Mariner (linear_3dof) with its
# rudder servo, classical RK4, dt 0.04 T, 2000 steps. The rudder command is a square
# wave with one command beyond the stops, so the servo slews (rate limit), settles
# (linear tail) and hits the +-30 deg command limiter:
#   +10 deg for T < 20.013, -10 deg for 20.013 <= T < 40.013, +10 deg again, and
#   +35 deg (limited to +30) for 60.013 <= T < 70.013.
# The switch times are off the step grid (dt 0.04) and off the RK half-steps on
# purpose: the hand-written loop of bench_rk4.cpp uses the same schedule, and its
# final state must agree with this scenario's to 1e-9.
# bench_rk4.cpp hard-codes every number below (and checks dt_T, the step count and
# the state layout against the loaded scenario): change both together.
scenario: bench_mariner_servo
description: "Benchmark: Mariner linear 3-DOF + rudder servo, RK4, 2000 steps, square-wave rudder command"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 80.0
  record_every: 1
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0, v: 0.0, r: 0.0}
    commands: {rudder_deg: 10.0}
    actuators:
      # Stated explicitly (the defaults come from the URDF rudder_joint limits, which
      # are 30 deg and 2 deg/s only to ~1e-11): K'g = (2/7)*LUC exactly as hand-written.
      - type: rudder_servo
        stops_deg: 30.0
        error_limit_deg: 7.0
        max_rate_deg_s: 2.0
        gain_form: code
        initial_deg: 0.0
events:
  - {type: command_pulse, vessel: A, command: rudder_deg, value: -10.0, from_T: 20.013, to_T: 40.013}
  - {type: command_pulse, vessel: A, command: rudder_deg, value: 35.0, from_T: 60.013, to_T: 70.013}
