# sweep_heading.yaml with the autopilot written in Python (examples/python/heading_law.py, the
# same law as the C++ heading_pid), for python/tests/test_optimize_sweep.py: the same metrics.
sweep: sweep_heading_python
scenario: ../../../examples/python/mariner_nonlinear_heading_20_python.yaml
set: [time.t_end_s=150]
design:
  type: grid
  parameters:
    guidance[0].params.Kp: [0.5, 1.0, 2.0]
    guidance[0].params.Kd_s: [5.0, 10.0]
metrics:
  final: [ship.psi_deg]
  max_abs: [ship.rudder_servo.delta_deg]
  costs:
    - {name: iae_heading, signal: heading_pid.error_deg, kind: iae}
