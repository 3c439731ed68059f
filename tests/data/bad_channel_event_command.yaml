# A command_pulse on a command no actuator of the vessel reads (`command:` may name any
# command of the vessel, checked when the channels are connected): reported at the event's
# type (11:11).
scenario: bad_channel_event_command
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    actuators: [{type: rudder_servo}]
events:
  - type: command_pulse
    vessel: A
    command: speed
    value: 1.5
