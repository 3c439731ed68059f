# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
heading_pid:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  guidance: [{type: heading_pid, vessel: A, period_T: 0.04, schedule: [{t_s: 0, psi_ref_deg: 10}]}]
