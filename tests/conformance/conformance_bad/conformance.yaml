# Minimal configurations of the deliberately broken test plugin (conformance_bad.cpp);
# undocumented_monitor has none on purpose.
hidden_state_rudder:
  vessels:
    - name: A
      hull: ../../../hulls/mariner/mariner.yaml
      actuators: [{type: hidden_state_rudder}]
kinematics_liar:
  vessels:
    - name: A
      hull: ../../../hulls/mariner/mariner.yaml
      actuators: [{type: rudder_servo}, {type: kinematics_liar}]
nan_when_turning:
  vessels:
    - name: A
      hull: ../../../hulls/mariner/mariner.yaml
      actuators: [{type: rudder_servo}]
      forces: [{type: nan_when_turning}]
signal_accumulator:
  vessels:
    - name: A
      hull: ../../../hulls/mariner/mariner.yaml
      actuators: [{type: signal_accumulator}]
