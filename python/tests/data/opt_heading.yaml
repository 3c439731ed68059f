# A small optimisation for the tests of helmsman.optimize (python/tests/test_optimize_sweep.py):
# Kp and Kd_s of the C++ heading_pid on the nonlinear Mariner's 20 deg heading change
# (examples/python/mariner_nonlinear_heading_20.yaml), IAE of the heading error (deg x T),
# 30 evaluations of Nelder-Mead. The gains are `set:` overrides (heading_pid has no tunables).
optimization: opt_heading
description: "tests: heading_pid gains on the nonlinear Mariner, IAE of the heading error"
scenario: ../../../examples/python/mariner_nonlinear_heading_20.yaml
parameters:
  - {name: Kp, set: "guidance[0].Kp", lower: 0.2, upper: 5.0, start: 1.0}
  - {name: Kd_s, set: "guidance[0].Kd_s", lower: 1.0, upper: 40.0, start: 10.0}
cost:
  terms:
    - {signal: heading_pid.error_deg, kind: iae}
optimizer:
  type: nlopt:LN_NELDERMEAD
  max_evaluations: 30
threads: 2
