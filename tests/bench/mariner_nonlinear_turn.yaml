# Benchmark scenario of tools/bench/bench_rk4 (case nonlinear_turn): the nonlinear Chislett and
# Strom-Tejsen Mariner (hulls/mariner_nonlinear, nonlinear_3dof) with its rudder servo and the
# standard turning-circle law (plugins/manoeuvres): 35 deg to starboard from T = 2, sampled at
# every step; classical RK4, dt 0.02 T, T 0-100 (5000 steps). The servo limits are stated
# explicitly (stops 40 deg, rate 5 deg/s as in the hull's URDF, error limit 7 deg), so that the
# hand-written loop of bench_rk4.cpp can use exact constants; its final state must agree with
# this scenario's to 1e-9. bench_rk4.cpp hard-codes these numbers: change both together.
scenario: bench_mariner_nonlinear_turn
description: "Benchmark: nonlinear Mariner + rudder servo + turning circle 35 deg, RK4 dt 0.02, 5000 steps"
time:
  integrator: rk4
  dt_T: 0.02
  t_end_T: 100.0
  record_every: 1
vessels:
  - name: ship
    hull: ../../hulls/mariner_nonlinear/mariner_nonlinear.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0, v: 0.0, r: 0.0}
    actuators:
      - type: rudder_servo
        stops_deg: 40.0
        error_limit_deg: 7.0
        max_rate_deg_s: 5.0
        gain_form: code
        initial_deg: 0.0
guidance:
  - type: turning_circle
    vessel: ship
    period_T: 0.02
    rudder_deg: 35
    side: starboard
    start_T: 2.0
