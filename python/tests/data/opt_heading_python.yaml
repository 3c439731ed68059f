# opt_heading.yaml with the autopilot written in Python (examples/python/heading_law.py, the
# same law as the C++ heading_pid), for python/tests/test_optimize_sweep.py: the same
# optimisation, so the same evaluations and optimum. Its candidates run on the optimiser's
# threads (not Python threads): each takes the GIL for the law's samples.
optimization: opt_heading_python
description: "tests: heading_pid gains on the nonlinear Mariner, IAE of the heading error"
scenario: ../../../examples/python/mariner_nonlinear_heading_20_python.yaml
parameters:
  - {name: Kp, set: "guidance[0].params.Kp", lower: 0.2, upper: 5.0, start: 1.0}
  - {name: Kd_s, set: "guidance[0].params.Kd_s", lower: 1.0, upper: 40.0, start: 10.0}
cost:
  terms:
    - {signal: heading_pid.error_deg, kind: iae}
optimizer:
  type: nlopt:LN_NELDERMEAD
  max_evaluations: 30
threads: 2
