# Table III-3 (Program #6): the six initial-condition runs of the approach with SWTCH, as one
# sweep over configs/uhrin1976/program06_swtch.yaml. Each case equals the single run
# configs/uhrin1976/program06_table_III_3_run<k>.yaml (the reproduce report's V-targets):
# X01 (A ahead), Y02 (B's lateral offset), DD (desired distance) and IS (side).
sweep: table_III_3
description: "Table III-3: six initial conditions of the RAS approach (Program #6)"
scenario: ../uhrin1976/program06_swtch.yaml
design:
  type: cases
  cases:
    - {"vessels[0].initial.x_L": 4.0, "vessels[1].initial.y_L": 0.30, "guidance[0].DD": 0.20, "guidance[0].side": 1}
    - {"vessels[0].initial.x_L": 3.0, "vessels[1].initial.y_L": 0.25, "guidance[0].DD": 0.20, "guidance[0].side": 1}
    - {"vessels[0].initial.x_L": 5.0, "vessels[1].initial.y_L": 0.00, "guidance[0].DD": 0.20, "guidance[0].side": 1}
    - {"vessels[0].initial.x_L": 5.0, "vessels[1].initial.y_L": 0.20, "guidance[0].DD": 0.15, "guidance[0].side": 1}
    - {"vessels[0].initial.x_L": 5.0, "vessels[1].initial.y_L": -0.40, "guidance[0].DD": 0.20, "guidance[0].side": 1}
    - {"vessels[0].initial.x_L": 5.0, "vessels[1].initial.y_L": -0.40, "guidance[0].DD": 0.20, "guidance[0].side": 0}
metrics:
  final: [rel.A.B.ADX, rel.A.B.ADY, B.psi_deg, B.u]
  max_abs: [B.rudder_deg]
  costs:
    - {name: iae_ady_30_35, signal: rel.A.B.ADY, kind: iae, target: 0.2, window_T: [30, 35]}
