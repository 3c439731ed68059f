# Minimal configurations of the types this plugin registers, one entry per registered type
# name: a scenario fragment (vessels, interactions, guidance, events, monitors, optionally
# time) in which the type appears, with paths relative to this file. The conformance suite
# (tests/conformance/README.md) builds each one and checks the type: finite derivatives at
# rest and perturbed, no trace of const calls, identical results on two threads, NaN inputs
# reported with the vessel, component and type.
tunnel_thruster:
  vessels:
    - name: A
      hull: ../../hulls/kvlcc2_l7/kvlcc2_l7.yaml
      commands: {propeller_rps: 10.0, thruster_percent: 50.0}
      actuators:
        - {type: steering_machine}
        - {type: mmg_propeller}
        - {type: mmg_rudder}
        - {type: tunnel_thruster, command: thruster_percent, max_thrust_N: 30}
