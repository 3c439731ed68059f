# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
hdgras_autopilot:          # ship B approaching A from astern, 0.4 L to starboard
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, initial: {x_L: 1.0}, actuators: [{type: rudder_servo}, {type: constant_speed}]}
    - name: B
      hull: ../../hulls/mariner/mariner.yaml
      initial: {y_L: 0.4, u: 1.2}
      actuators: [{type: rudder_servo}, {type: propulsion_first_order_delay, command_form: speed, base_speed: 1.0}]
      sensors: [{type: range_bearing, target: A}]
      commands: {speed: 1.2}
  guidance: [{type: hdgras_autopilot, vessel: B, period_T: 0.04, side: 1, DD: 0.2, schedule: swtch}]
