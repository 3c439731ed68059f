# A guidance law writing a command no actuator reads: turning_circle told to write
# `nosuch` on a vessel whose rudder servo reads rudder_deg; reported at the law's type (12:11).
scenario: bad_channel_unread_guidance_command
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    actuators:
      - type: rudder_servo
guidance:
  - vessel: A
    type: turning_circle
    command: nosuch
    rudder_deg: 20
