# The passing scenario of Figures II-13..II-16 (seed line 531): reference ship A at 15 kt,
# approach ship B at 22.5 kt starting 5 L astern and 0.4 L abeam (to starboard), rudders
# amidships, interaction forces from SLOPES on the control ship only (seed line 529).
# Both speeds are held constant (no speed law; the figures show the effect of the
# interaction on an uncontrolled ship). The thesis's "passing at 105.6 feet" (0.2 L)
# contradicts the 0.4 L start (AMBIGUOUS, digest dynamics-and-environment.md 9.1 item 12):
# passing_slopes_0p2L.yaml is the same run starting 0.2 L abeam.
# Recorded: interaction_slopes.B.{Y,N} (prime units) beside the motions.
scenario: passing_slopes
description: "Passing: A 15 kt, B 22.5 kt from 5 L astern, 0.4 L abeam, rudders amidships, SLOPES on B (Figs. II-13..II-16)"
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
    initial: {x_L: 0.0, y_L: 0.4, psi_deg: 0.0, u: 1.5}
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
