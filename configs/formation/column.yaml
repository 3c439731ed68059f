# Column of 4 Mariners: G leads; C1, C2, C3 keep station 3 L astern of the next ship ahead
# (C1 on G, C2 on C1, C3 on C2), i.e. at 0, -3, -6, -9 L of the guide in steady running.
# Each ship senses only the ship ahead (range_bearing) and its own motion. See
# plugins/guidance_formation/README.md.
scenario: formation_column
description: "Column of four Mariners, 3 L apart, through a 36 deg guide turn"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 70.0
  record_every: 5
vessels:
  - name: G                # guide ship, 15 kt, rudder scripted below
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: constant_speed
  - name: C1
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -3.3, y_L: 0.15, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay   # engine: delay 4.88 s + lag G = 0.092/s
        command_form: speed
        base_speed: 1.0
    sensors:
      - type: range_bearing                  # RBMEAS to the ship it keeps station on
        target: G
  - name: C2
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -6.4, y_L: -0.2, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay   # engine: delay 4.88 s + lag G = 0.092/s
        command_form: speed
        base_speed: 1.0
    sensors:
      - type: range_bearing                  # RBMEAS to the ship it keeps station on
        target: C1
  - name: C3
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -8.7, y_L: 0.2, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay   # engine: delay 4.88 s + lag G = 0.092/s
        command_form: speed
        base_speed: 1.0
    sensors:
      - type: range_bearing                  # RBMEAS to the ship it keeps station on
        target: C2
interactions:
  - type: interaction_slopes   # every pair i<j, the earlier vessel as the pair's reference
    pairs: all
    evaluate: per_step
    grid: coded
    interpolation: legacy
    apply_to: both
guidance:
  - type: formation_station
    id: station_C1
    vessel: C1
    guide: G
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: -3.0, across_L: 0.0}
    heading: {cross_gain: 0.35}   # ~1/3 rad/L: a leader's heading correction (0.35 e) moves
                                  # the station 3 L astern by 1.05 e, about no growth down the column
  - type: formation_station
    id: station_C2
    vessel: C2
    guide: C1
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: -3.0, across_L: 0.0}
    heading: {cross_gain: 0.35}   # ~1/3 rad/L: a leader's heading correction (0.35 e) moves
                                  # the station 3 L astern by 1.05 e, about no growth down the column
  - type: formation_station
    id: station_C3
    vessel: C3
    guide: C2
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: -3.0, across_L: 0.0}
    heading: {cross_gain: 0.35}   # ~1/3 rad/L: a leader's heading correction (0.35 e) moves
                                  # the station 3 L astern by 1.05 e, about no growth down the column
events:
  # Guide turn to starboard: rudder -10 deg for 1.5 T. The linear Mariner's steady
  # r'/delta = -2.4371, so the heading change is 2.4371 * 0.17453 rad * 1.5 T = 0.638 rad
  # = 36.6 deg (the servo's ramps at 2 deg/s cancel: same area on and off).
  - type: command_pulse
    vessel: G
    command: rudder_deg
    value: -10.0
    from_T: 25.0
    to_T: 26.5
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
