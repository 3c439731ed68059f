# A small sweep for the tests of helmsman.sweep (python/tests/test_optimize_sweep.py): a 3 x 2
# grid of the heading_pid gains on the nonlinear Mariner's 20 deg heading change.
sweep: sweep_heading
scenario: ../../../examples/python/mariner_nonlinear_heading_20.yaml
set: [time.t_end_s=150]
design:
  type: grid
  parameters:
    guidance[0].Kp: [0.5, 1.0, 2.0]
    guidance[0].Kd_s: [5.0, 10.0]
metrics:
  final: [ship.psi_deg]
  max_abs: [ship.rudder_servo.delta_deg]
  costs:
    - {name: iae_heading, signal: heading_pid.error_deg, kind: iae}
