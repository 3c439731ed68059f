# A 1,000-case Monte Carlo of the RAS approach and turn in waves (beyond the thesis): wave
# seed per case, wave length and direction, and +-10 % uncertainty of the control ship's
# rudder sway-force coefficient Ydelta. Reports the collision-warning rate (summary.json
# metrics.collision_warnings) and the station-error distribution (cost.iae_ady_30_35).
# The seeds derive from `seed` and the case index (never from time or rank).
sweep: monte_carlo_waves
description: "Monte Carlo: wave seeds, WL, WD, +-10 % hull rudder coefficients (Program #7 system)"
scenario: ../uhrin1976/program07_waves.yaml
seed: 1975
seeds: ["vessels[1].forces[0].seed"]
design:
  type: monte_carlo
  samples: 1000
  parameters:
    vessels[1].forces[0].WL: {distribution: uniform, low: 0.5, high: 1.5}
    vessels[1].forces[0].WD_deg: {distribution: uniform, low: -30.0, high: 30.0}
    # -10 % .. +10 % on the control ship's rudder sway force Ydelta (0.0027), in five levels
    vessels[1].hull_set:
      distribution: choice
      values: ["[coefficients.Ydelta=0.00243]", "[coefficients.Ydelta=0.002565]", "[coefficients.Ydelta=0.0027]",
               "[coefficients.Ydelta=0.002835]", "[coefficients.Ydelta=0.00297]"]
metrics:
  final: [rel.A.B.ADX, rel.A.B.ADY]
  max_abs: [B.rudder_deg]
  costs:
    - {name: iae_ady_30_35, signal: rel.A.B.ADY, kind: iae, target: 0.2, window_T: [30, 35]}
