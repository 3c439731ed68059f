# Computer Program #2 (seed lines 6225-6265): the rudder servo of Fig. II-4, Table II-4
# (seed lines 405-424), Figure II-6: six passes, commands +30, +25, ..., +5 deg from
# initial rudder 0. The six passes are six independent vessels here (they do not
# interact), so one run gives all six curves. FINTIM = 1.7 T (35.4 s), DELT = 0.04.
# The listing has TITLE TRAPZ but its INTEG card is lost; TRAPZ is used (README).
scenario: program02_rudder_fig_II_6
description: "Program #2, Fig. II-6: rudder servo step commands (Table II-4)"
time:
  integrator: trapz
  dt_T: 0.04
  t_end_T: 1.7
vessels:
  - name: curve1
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0}
    commands: {rudder_deg: 30.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
  - name: curve2
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.5}
    commands: {rudder_deg: 25.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
  - name: curve3
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 1.0}
    commands: {rudder_deg: 20.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
  - name: curve4
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 1.5}
    commands: {rudder_deg: 15.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
  - name: curve5
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 2.0}
    commands: {rudder_deg: 10.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
  - name: curve6
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 2.5}
    commands: {rudder_deg: 5.0}      # D2DDES
    actuators:
      - type: rudder_servo
        initial_deg: 0.0            # D2DIC
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
