# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
steering_machine:          # on the KVLCC2 L7 with its default equipment
  vessels:
    - {name: A, hull: ../../hulls/kvlcc2_l7/kvlcc2_l7.yaml, commands: {propeller_rps: 10.0, rudder_deg: 5.0}}
