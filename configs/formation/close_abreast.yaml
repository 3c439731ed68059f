# Close line abreast (replenishment of two ships at once): S and P 0.3 L (158 ft) abeam
# of the guide, inside SLOPES's lateral cut-off (|ADY| < 0.4734 L) with it, but 0.6 L from
# each other, beyond it: the G-S and G-P pairs feel interaction, the S-P pair does not.
scenario: formation_close_abreast
description: "Close line abreast, 0.3 L each side of the guide (pairwise interaction)"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 40.0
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
    initial: {x_L: -0.1, y_L: 0.34, psi_deg: 0.0, u: 1.0}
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
    initial: {x_L: 0.1, y_L: -0.34, psi_deg: 0.0, u: 1.0}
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
    station: {along_L: 0.0, across_L: 0.3}
  - type: formation_station
    id: station_P
    vessel: P
    guide: G
    period_T: 0.04
    sensor: range_bearing
    station: {along_L: 0.0, across_L: -0.3}
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
