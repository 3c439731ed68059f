# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
rudder_servo:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}], commands: {rudder_deg: 5.0}}
rudder_step:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_step, angle_rad: 0.1, at_T: 0.5}]}
rudder_ramp:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_ramp, start_T: 0.5, rate_deg_per_T: 40.0, cap_rad: 0.2}]}
