# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
turning_circle:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  guidance: [{type: turning_circle, vessel: A, period_T: 0.04, start_T: 0.4}]
zigzag:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  guidance: [{type: zigzag, vessel: A, period_T: 0.04, rudder_deg: 10, heading_deg: 1, start_T: 0.4}]
pull_out:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  guidance: [{type: pull_out, vessel: A, period_T: 0.04, start_T: 0.4, min_hold_T: 1.0, hold_T: 2.0}]
spiral:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  guidance: [{type: spiral, vessel: A, period_T: 0.04, start_T: 0.4, dwell_T: 1.0}]
