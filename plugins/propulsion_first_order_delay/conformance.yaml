# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
direct_speed:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}, {type: direct_speed}], commands: {speed: 1.1}}
propulsion_first_order_delay:
  vessels:
    - name: A
      hull: ../../hulls/mariner/mariner.yaml
      actuators: [{type: rudder_servo}, {type: propulsion_first_order_delay, command_form: speed, base_speed: 1.0}]
      commands: {speed: 1.2}
constant_speed:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}, {type: constant_speed}]}
