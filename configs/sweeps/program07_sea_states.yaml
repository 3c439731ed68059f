# Program #7: the approach and turn in waves over the sea-state grid of the thesis (wave
# length WL, direction WD, amplitude WFMA; seed lines 6874-6877), as one sweep over
# configs/uhrin1976/program07_waves.yaml (the configs/uhrin1976/program07_sea_*.yaml files are
# single cases of it).
sweep: program07_sea_states
description: "Program #7 sea-state grid: WL x WD x WFMA"
scenario: ../uhrin1976/program07_waves.yaml
design:
  type: grid
  parameters:
    vessels[1].forces[0].WL: [0.5, 1.0, 1.5]
    vessels[1].forces[0].WD_deg: [-15.0, 15.0]
    vessels[1].forces[0].WFMA: [0.05685, 0.1137]
metrics:
  final: [rel.A.B.ADX, rel.A.B.ADY]
  max_abs: [B.rudder_deg]
  costs:
    - {name: iae_ady_30_35, signal: rel.A.B.ADY, kind: iae, target: 0.2, window_T: [30, 35]}
