# Number out of the range of a double: 1e400 (7:28).
scenario: bad_number_overflow
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    commands: {rudder_deg: 1e400}
    actuators: [{type: rudder_servo}]  # reads rudder_deg, so the value itself is checked
