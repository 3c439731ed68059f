# Robustness map of the RAS approach (beyond the thesis): the station error at the end of the
# approach over a grid of initial longitudinal (X01: A ahead of B) and lateral (Y02) offsets
# of the control ship, to starboard and to port of the reference ship, in calm water.
# tools/plot draws the two-parameter heat maps. For waves, sweep program07_waves.yaml the same way.
sweep: ras_robustness_map
description: "RAS approach robustness: station error over initial offsets (Program #6 system)"
scenario: ../uhrin1976/program06_swtch.yaml
set: [time.t_end_T=30]
design:
  type: grid
  parameters:
    vessels[0].initial.x_L: [2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    vessels[1].initial.y_L: [-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6]
metrics:
  final: [rel.A.B.ADX, rel.A.B.ADY]
  max_abs: [B.rudder_deg]
  costs:
    - {name: iae_ady_25_30, signal: rel.A.B.ADY, kind: iae, target: 0.2, window_T: [25, 30]}
