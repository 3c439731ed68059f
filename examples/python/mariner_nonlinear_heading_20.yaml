# A 20 deg heading change of the nonlinear Mariner (hulls/mariner_nonlinear, Chislett and
# Strom-Tejsen 1965) under the C++ heading autopilot `heading_pid` (plugins/guidance_heading_pid)
# driving the rudder servo (stops and rate from the hull's URDF). The reference steps from 0 to
# 20 deg (to starboard) at t = 10 s. examples/python/tune_autopilot.py tunes Kp and Kd_s of
# the same law written in Python (mariner_nonlinear_heading_20_python.yaml) through set=
# overrides; the cost is the integral of |heading_pid.error_deg| over t_s.
#
# L/u1 = 20.85 s, so t_end_s = 250 s is 12 T; dt_T = 0.02 (0.42 s); the autopilot is sampled
# every 0.04 T (0.83 s).
scenario: mariner_nonlinear_heading_20
description: "Nonlinear Mariner, rudder servo, heading_pid: 0 -> 20 deg at t = 10 s"
time: {integrator: rk4, dt_T: 0.02, t_end_s: 250}
vessels:
  - name: ship
    hull: ../../hulls/mariner_nonlinear/mariner_nonlinear.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo      # stops and rate from the hull URDF
guidance:
  - type: heading_pid
    vessel: ship
    period_T: 0.04
    schedule: [{t_s: 0, psi_ref_deg: 0}, {t_s: 10, psi_ref_deg: 20}]
    Kp: 1.0                     # rudder deg per deg of heading error
    Kd_s: 10.0                  # rudder deg per deg/s of yaw rate
    Ki_per_s: 0.01              # a little integral action holds the trim rudder (1.1 deg port)
