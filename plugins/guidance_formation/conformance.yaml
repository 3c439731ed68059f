# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
formation_station:         # B keeps station 0.5 L astern and 0.4 L to starboard of A
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, initial: {x_L: 1.0}, actuators: [{type: rudder_servo}, {type: constant_speed}]}
    - name: B
      hull: ../../hulls/mariner/mariner.yaml
      initial: {y_L: 0.4, u: 1.2}
      actuators: [{type: rudder_servo}, {type: propulsion_first_order_delay, command_form: speed, base_speed: 1.0}]
      sensors: [{type: range_bearing, target: A}]
  guidance: [{type: formation_station, vessel: B, guide: A, period_T: 0.04, station: {along_L: -0.5, across_L: 0.4}}]
