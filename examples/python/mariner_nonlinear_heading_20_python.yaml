# mariner_nonlinear_heading_20.yaml with the autopilot written in Python: heading_law.py
# beside this file, the same law as the C++ heading_pid (plugins/guidance_python/README.md).
# `id: heading_pid` records its columns under the C++ law's names (heading_pid.error_deg ...),
# so both scenarios write the same CSV columns, with the same numbers
# (python/tests/test_python_law.py). examples/python/tune_autopilot.py tunes its gains
# through set= overrides (guidance[0].params.Kp, guidance[0].params.Kd_s).
scenario: mariner_nonlinear_heading_20_python
description: "Nonlinear Mariner, rudder servo, a Python heading autopilot: 0 -> 20 deg at t = 10 s"
time: {integrator: rk4, dt_T: 0.02, t_end_s: 250}
vessels:
  - name: ship
    hull: ../../hulls/mariner_nonlinear/mariner_nonlinear.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo      # stops and rate from the hull URDF
guidance:
  - type: python
    id: heading_pid
    vessel: ship
    period_T: 0.04
    module: heading_law         # heading_law.py, found beside this file (path: defaults to it)
    class: HeadingPID
    commands: [rudder_deg]
    params:
      schedule: [{t_s: 0, psi_ref_deg: 0}, {t_s: 10, psi_ref_deg: 20}]
      Kp: 1.0                   # rudder deg per deg of heading error
      Kd_s: 10.0                # rudder deg per deg/s of yaw rate
      Ki_per_s: 0.01            # per s
