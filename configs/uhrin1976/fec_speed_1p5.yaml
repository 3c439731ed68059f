# FEC (RECONSTRUCTED; seed lines 3596-3678, prose 1407-1423; guidance digest 7.4): the
# simplified speed-switch cost program, "only the longitudinal direction", for one approach
# speed SPD02 = 1.5 (replenishment speed SPD01 = 1.0). Ship B starts ADX0 = -1.1 L astern at
# SPD02 (the digest's recommended defaults), same heading, zero rudder, no interaction, so only
# the speed loop acts: SPDREC(ADX, SPD01, SPD02, SW) -> delay -> first-order lag G*LUC with
# K = 21.73/22.0 (propulsion_first_order_delay). The digest's best-matching delay is "DELAY at
# each RKLDEQ entry, KD = 3", i.e. about 3/4 of a step: delay_s = 0.03 T * LUC = 0.625 s
# (AMBIGUOUS, approximated by a transport delay). Positions are integrated by the hull (RK),
# not by FEC's once-per-step Euler update (a small, documented difference).
# The cost J = int_0^10 T |ADX| dT with FE = 1.0E06 once |ADX| > 2 is
# configs/optimize/fec_speed.yaml; SW is set per candidate as guidance[0].SW.
scenario: fec_speed_1p5
description: "FEC: 1-D speed switching, SPD02 1.5 -> SPD01 1.0, B from 1.1 L astern, T 0-10"
time: {integrator: rk_gill, dt_T: 0.04, t_end_T: 10.0}   # DT = 0.04, final T = 10 (seed 3599-3601)
# no collision monitor (the speed-switching study has no ship alongside)
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, psi_deg: 0.0, u: 1.0}
    commands: {rudder_deg: 0.0}
    actuators:
      - {type: constant_speed, speed: 1.0}                # SPD01
      - {type: rudder_servo}
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -1.1, y_L: 0.2, psi_deg: 0.0, u: 1.5}  # ADX0 = -1.1, Y(1) = SPD02
    commands: {rudder_deg: 0.0, speed: 1.5}
    actuators:
      - type: propulsion_first_order_delay                # YDOT(1) = (K*(SPDEL+SPDDER) - Y(1))*G*XLUC
        command_form: speed
        base_speed: 1.0                                   # SPDDER = SPD01/K
        delay_s: 0.625                                    # KD = 3 entries of RKLDEQ (see above)
      - {type: rudder_servo}
guidance:
  - type: ras_speed
    vessel: B
    period_T: 0.04
    law: spdrec                                           # SPDDES = SPDREC(ADX,SPD01,SPD02,SW)
    reference: A
    SPD01: 1.0
    SPD02: 1.5
    SW: 0.729                                             # Table III-4 optimum for SPD02 = 1.5
    evaluate: per_stage
