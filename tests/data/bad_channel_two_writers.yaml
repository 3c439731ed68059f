# Two rudder servos with different ids both writing the signal rudder_rad: one writer per
# signal; reported at the second writer's type (10:15).
scenario: bad_channel_two_writers
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    actuators:
      - type: rudder_servo
      - type: rudder_servo
        id: second_servo
