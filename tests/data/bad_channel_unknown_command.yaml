# A `commands:` entry naming a command no component of the vessel reads: reported at the
# misspelt key's value (8:29), listing the commands the vessel's actuators read.
scenario: bad_channel_unknown_command
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    commands: {rudderr_deg: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay
