# Line abreast: S keeps 1.0 L to the guide's starboard, P 1.0 L to its port, both on
# the guide's beam, sensing only the guide (range_bearing) and their own motion.
scenario: formation_line_abreast
description: "Line abreast of three Mariners, 1.0 L apart, through a 36 deg guide turn"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 60.0
  record_every: 5
vessels:
  - name: G                # guide ship, 15 kt, rudder scripted below
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: constant_speed
  - name: S
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -0.3, y_L: 1.25, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay   # engine: delay 4.88 s + lag G = 0.092/s
        command_form: speed
        base_speed: 1.0
    sensors:
      - type: range_bearing                  # RBMEAS to the ship it keeps station on
        target: G
  - name: P
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.25, y_L: -0.8, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: propulsion_first_order_delay   # engine: delay 4.88 s + lag G = 0.092/s
        command_form: speed
        base_speed: 1.0
    sensors:
      - type: range_bearing                  # RBMEAS to the ship it keeps station on
        target: G
interactions:
  - type: interaction_slopes   # every pair i<j, the earlier vessel as the pair's reference
    pairs: all
    evaluate: per_step
    grid: coded
    interpolation: legacy
    apply_to: both
guidance:
  - type: formation_station
    id: station_S
    vessel: S
    guide: G
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: 0.0, across_L: 1.0}
  - type: formation_station
    id: station_P
    vessel: P
    guide: G
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: 0.0, across_L: -1.0}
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
