# Program #7: the approach and turn in waves over the sea-state grid of the thesis (wave
# length WL, direction WD, amplitude WFMA; seed lines 6874-6877), as one sweep over
# configs/uhrin1976/program07_waves.yaml (the configs/uhrin1976/program07_sea_*.yaml files are
# single cases of it).
# Case 7 (WL 1.0, WD +15, WFMA 0.1137; not one of the thesis's ten sea states) loses station
# after A's turn at T = 35: final ADY 1.17 L. This is the controller's limit, not a defect. The
# latched turn-set gains (RGN 50, VFBG 0.084, no damping override once N > 150) drive the rudder
# to its 30 deg limits. The Mariner's 2 deg/s servo lags the command, so the heading swing grows
# until |AMDY| > 0.05 returns SWTCH to the approach set. All 8 other wave seeds lose station as
# well. At dt_T 0.02 and 0.01 it is lost too, or B closes on A with collision warnings. With a
# 3 deg/s servo the station holds (ADY 0.1999).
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
