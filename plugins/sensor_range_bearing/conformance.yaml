# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
range_bearing:             # B measures ranges and bearings to A's reflectors
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, initial: {x_L: 1.0}, actuators: [{type: rudder_servo}, {type: constant_speed}]}
    - name: B
      hull: ../../hulls/mariner/mariner.yaml
      initial: {y_L: 0.4}
      actuators: [{type: rudder_servo}, {type: constant_speed}]
      sensors: [{type: range_bearing, target: A}]
