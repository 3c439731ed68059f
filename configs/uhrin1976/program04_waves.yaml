# Computer Program #4 (seed lines 6340-6367; Table II-5, seed lines 633-652): the simple
# wave generator alone, Figures II-17..II-22. Six runs: WL = 0.5, 1.0, 1.5 ship lengths at
# WD = 15 and 30 deg, with YAWDP2 = 0, CDOT2 = 1.5, WS = 5 kt, WFMA = 0.1137 (seed lines
# 587-597). The runs are six independent vessels here; the waves are recorded, not applied
# (apply: false), so heading and speed stay at 0 deg and 1.5 as the program assumed.
# Curves: WX = <run>.waves_uhrin1976.WX (1), WY (2), WN (3). The listing's FINTIM is lost;
# 10 T covers the ramp (4.548 T) and several encounter periods.
scenario: program04_waves
description: "Program #4: wave generator, Table II-5 runs 1-6 (Figs. II-17..II-22)"
time:
  integrator: rk4
  dt_T: 0.04
  t_end_T: 10.0
vessels:
  - name: run1   # Fig. II-17
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 0.5
        WD_deg: 15.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
  - name: run2   # Fig. II-18
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 2.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 1.0
        WD_deg: 15.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
  - name: run3   # Fig. II-19
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 4.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 1.5
        WD_deg: 15.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
  - name: run4   # Fig. II-20
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 6.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 0.5
        WD_deg: 30.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
  - name: run5   # Fig. II-21
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 8.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 1.0
        WD_deg: 30.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
  - name: run6   # Fig. II-22
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 10.0, psi_deg: 0.0, u: 1.5}
    actuators:
      - type: constant_speed      # CDOT2 = 1.5
    forces:
      - type: waves_uhrin1976
        WL: 1.5
        WD_deg: 30.0
        WS_kt: 5.0
        WFMA: 0.1137
        apply: false
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
