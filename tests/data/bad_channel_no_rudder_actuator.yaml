# hdgras_autopilot steers B, which has no rudder servo: nothing reads the rudder_deg the law
# writes; reported at the law's type (19:11), listing B's commands (only speed).
scenario: bad_channel_no_rudder_actuator
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    actuators: [{type: constant_speed}]
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -2.0, y_L: 0.2}
    actuators:
      - type: propulsion_first_order_delay
    sensors:
      - type: range_bearing
        target: A
guidance:
  - vessel: B
    type: hdgras_autopilot
    sensor: range_bearing
