# Variant of passing_slopes.yaml starting 0.2 L (105.6 ft) abeam, the figure's "passing at
# 105.6 feet" (seed line 531). See passing_slopes.yaml.
scenario: passing_slopes_0p2L
description: "Passing: A 15 kt, B 22.5 kt from 5 L astern, 0.2 L abeam (105.6 ft), rudders amidships, SLOPES on B (Figs. II-13..II-16)"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 30.0
  record_every: 5
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 5.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_servo
      - type: constant_speed
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.2, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: rudder_servo
      - type: constant_speed
interactions:
  - type: interaction_slopes
    reference: A
    other: B
    evaluate: per_step        # DSL DYNAMIC section: once per DELT (digest 2.5)
    grid: coded
    interpolation: legacy
    apply_to: control
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
