# A small sweep for examples/python/walkthrough.py: the proportional gain Kp of the heading
# autopilot of mariner_nonlinear_heading_20.yaml (C++ heading_pid) over four values, with
# the derivative gain Kd_s = 10 s; metrics: the final heading (deg), the largest rudder angle
# (deg) and the IAE of the heading error (deg x T).
sweep: walkthrough_gains
scenario: mariner_nonlinear_heading_20.yaml
set: [time.t_end_s=150]
design:
  type: grid
  parameters:
    guidance[0].Kp: [0.5, 1.0, 2.0, 4.0]
metrics:
  final: [ship.psi_deg]
  max_abs: [ship.rudder_servo.delta_deg]
  costs:
    - {name: iae_heading, signal: heading_pid.error_deg, kind: iae}
