# Minimal configurations of the framework's built-in types (framework/src/builtins.cpp), in
# the format of the plugins' conformance.yaml files (README.md in this folder).
command_pulse:
  vessels:
    - {name: A, hull: ../../hulls/mariner/mariner.yaml, actuators: [{type: rudder_servo}]}
  events: [{type: command_pulse, vessel: A, command: rudder_deg, value: 5.0, from_T: 0.5, to_T: 1.5}]
