# Computer Program #1 (seed lines 6080-6200): linear response of the Mariner, ramp vs
# step rudder. Two identical ships start superimposed at the origin; ship A gets a 15 deg
# step rudder at T = 2 (D1 = 0.2618*STEP(2.0)), ship B a 2 deg/s ramp to the same angle
# (D2 = RAMP(2.0)*DELRM*DRC, capped at 0.2618 rad). Figures II-2 (geographic) and II-3
# (yaw difference YAWDD = YAWD1 - YAWD2). INTEG TRAPZ, DELT = 0.04, FINTIM = 30.
scenario: program01_step_vs_ramp
description: "Program #1: step (A) vs ramp (B) 15 deg rudder at T = 2 (Figs. II-2, II-3)"
time:
  integrator: trapz      # INTEG TRAPZ (seed line 6088)
  dt_T: 0.04             # DELT (seed line 6196)
  t_end_T: 30.0          # FINIM=30. (OCR of FINTIM)
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_step
        angle_rad: 0.2618
        at_T: 2.0
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    actuators:
      - type: rudder_ramp
        start_T: 2.0
        rate_deg_per_T: 41.6953   # DELRM = 2 deg/s * LUC (seed line 6118)
        cap_rad: 0.2618
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
