# Table III-4 as a sweep of optimisations (beyond the thesis's single FEC run): the speed-
# switching factor SW that minimises the FEC cost (configs/optimize/fec_speed.yaml: ITAE of ADX
# over T 0-10, BOXPLX) for approach speeds SPD02 of the control ship from 1.2 to 2.0. Every
# case runs the whole optimisation with its overrides and records best.SW, cost, evaluations.
# Thesis SW (Table III-4): .585 .626 .683 .729 .763 .7936 .82 .85 .865. BOXPLX on one variable
# has only 2 vertices and may stall on this flat cost (helmsman reproduce V32 uses a 1-D search).
sweep: fec_sw_over_spd02
optimization: ../optimize/fec_speed.yaml
design:
  type: cases
  cases:
    - {"vessels[1].initial.u": 1.2, "vessels[1].commands.speed": 1.2, "guidance[0].SPD02": 1.2}
    - {"vessels[1].initial.u": 1.3, "vessels[1].commands.speed": 1.3, "guidance[0].SPD02": 1.3}
    - {"vessels[1].initial.u": 1.4, "vessels[1].commands.speed": 1.4, "guidance[0].SPD02": 1.4}
    - {"vessels[1].initial.u": 1.5, "vessels[1].commands.speed": 1.5, "guidance[0].SPD02": 1.5}
    - {"vessels[1].initial.u": 1.6, "vessels[1].commands.speed": 1.6, "guidance[0].SPD02": 1.6}
    - {"vessels[1].initial.u": 1.7, "vessels[1].commands.speed": 1.7, "guidance[0].SPD02": 1.7}
    - {"vessels[1].initial.u": 1.8, "vessels[1].commands.speed": 1.8, "guidance[0].SPD02": 1.8}
    - {"vessels[1].initial.u": 1.9, "vessels[1].commands.speed": 1.9, "guidance[0].SPD02": 1.9}
    - {"vessels[1].initial.u": 2.0, "vessels[1].commands.speed": 2.0, "guidance[0].SPD02": 2.0}
