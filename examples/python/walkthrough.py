#!/usr/bin/env python3
"""A walkthrough of Helmsman from Python, notebook-style: a plain .py file with `# %%` cells
(VS Code, Spyder, PyCharm and jupytext run them one at a time; `python3 walkthrough.py OUT`
runs them all and writes the figures to OUT, default out/walkthrough).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/walkthrough.py out/walkthrough

1. a hull and a scenario      2. a run, its columns, a plot      3. a standard manoeuvre
4. a small sweep               5. a guidance law written in Python, in this file

Units: t_s seconds; T = t u1 / L nondimensional; x_L, y_L ship lengths (north, east);
psi_deg degrees (clockwise from north); u, v units of u1; r rad per unit T; rudder degrees
(positive turns to port).
"""
# %% 1. Set-up: the package, headless plots, where the files are
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed; figures go to PNG files
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import helmsman  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/walkthrough")
OUT.mkdir(parents=True, exist_ok=True)
print("plugins:", len(helmsman.plugins()), "types, e.g. hulls",
      sorted(e["type"] for e in helmsman.plugins() if e["interface"] == "Hull"))

# %% 2. A hull and a scenario: the nonlinear Mariner under the C++ heading autopilot
sc = helmsman.load(HERE / "mariner_nonlinear_heading_20.yaml")
ship = sc.vessels[0]
print(f"{sc.name}: hull {ship['hull_model']} ({pathlib.Path(ship['hull']).name}), "
      f"L = {ship['length_ft']:.1f} ft, actuators {ship['actuators']}, commands {ship['commands']}")
print(f"{sc.integrator}, dt_T = {sc.dt_T}, t_end_T = {sc.t_end_T:.2f}; one unit of T is {sc.time_scale_s:.2f} s")

# %% 3. A run: every column of the CLI's timeseries.csv as a numpy array
res = sc.run()
print(res, "- columns:", ", ".join(res.columns[:8]), "...")
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
ax1.plot(res["t_s"], res["ship.psi_deg"], label="heading")
ax1.plot(res["t_s"], res["heading_pid.psi_ref_deg"], "k:", label="reference")
ax1.set_ylabel("heading psi (deg)")
ax1.legend()
ax2.plot(res["t_s"], res["ship.rudder_servo.delta_deg"])
ax2.set_ylabel("rudder delta (deg)")
ax2.set_xlabel("time t (s)")
fig.savefig(OUT / "heading_change.png", dpi=90, bbox_inches="tight")
plt.close(fig)
print(f"final heading {res['ship.psi_deg'][-1]:.2f} deg; wrote {OUT / 'heading_change.png'}")

# %% 4. A standard manoeuvre: the turning circle of the Mariner (35 deg rudder to starboard)
m = helmsman.manoeuvre(ROOT / "hulls" / "mariner" / "mariner.yaml", type="turning_circle", side="starboard")
print(f"turning circle: advance {m['advance_L']:.2f} L, tactical diameter {m['tactical_diameter_L']:.2f} L; "
      f"IMO advance limit {m['imo']['advance']['limit']} L: {m['imo']['advance']['result']}")
fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(m["track"]["y_L"], m["track"]["x_L"])
ax.set_xlabel("east y (L)")
ax.set_ylabel("north x (L)")
ax.set_aspect("equal", adjustable="datalim")
ax.set_title("Mariner turning circle")
fig.savefig(OUT / "turning_circle.png", dpi=90, bbox_inches="tight")
plt.close(fig)

# %% 5. A small sweep: four proportional gains of the autopilot, on threads
sw = helmsman.sweep(HERE / "sweep_gains.yaml", threads=2)
for Kp, psi, delta, iae in zip(sw["guidance[0].Kp"], sw["final.ship.psi_deg"],
                               sw["max_abs.ship.rudder_servo.delta_deg"], sw["cost.iae_heading"]):
    print(f"  Kp = {Kp:4.1f}: final heading {psi:6.2f} deg, max rudder {delta:5.2f} deg, IAE {iae:7.2f} deg T")
print("median IAE over the cases:", sw.summary["metrics"]["cost.iae_heading"]["median"])


# %% 6. A guidance law written in Python, here in this file
# A proportional-derivative autopilot. Helmsman imports it by name (module __main__: this
# script, or the notebook) and builds one instance per run, cls(params, info); update(ctx)
# returns the commands it writes. ctx.own is the controlled ship: x, y (L), psi (rad),
# u, v (u1), r (rad per unit T); ctx.t_s is the time in seconds.
class PD:
    columns = ("error_deg",)  # recorded as <id>.error_deg

    def __init__(self, params, info):
        self.Kp, self.Kd_s, self.psi_ref = params["Kp"], params["Kd_s"], params["psi_ref_deg"]
        self.T_to_s = info["time_scale_s"]
        self.error = 0.0

    def update(self, ctx):
        self.error = self.psi_ref - math.degrees(ctx.own.psi) if ctx.t_s >= 10 else 0.0
        r_deg_s = math.degrees(ctx.own.r) / self.T_to_s
        rudder = self.Kp * self.error - self.Kd_s * r_deg_s
        return {"rudder_deg": -max(-35.0, min(35.0, rudder))}  # positive rudder turns to port

    def record(self):
        return (self.error,)


law_scenario = OUT / "python_law.yaml"
law_scenario.write_text(f"""\
scenario: walkthrough_python_law
time: {{integrator: rk4, dt_T: 0.02, t_end_s: 250}}
vessels:
  - name: ship
    hull: {ROOT / "hulls" / "mariner_nonlinear" / "mariner_nonlinear.yaml"}
    initial: {{u: 1.0}}
    actuators: [{{type: rudder_servo}}]
guidance:
  - {{type: python, id: pd, vessel: ship, period_T: 0.04, module: __main__, class: PD,
      commands: [rudder_deg], params: {{Kp: 1.0, Kd_s: 10.0, psi_ref_deg: 20.0}}}}
""")
py_res = helmsman.load(law_scenario).run()
print(f"Python PD law: final heading {py_res['ship.psi_deg'][-1]:.2f} deg "
      f"(C++ heading_pid with a little integral action: {res['ship.psi_deg'][-1]:.2f} deg)")
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(res["t_s"], res["ship.psi_deg"], label="C++ heading_pid")
ax.plot(py_res["t_s"], py_res["ship.psi_deg"], "--", label="Python PD (this file)")
ax.set_xlabel("time t (s)")
ax.set_ylabel("heading psi (deg)")
ax.legend()
fig.savefig(OUT / "python_law.png", dpi=90, bbox_inches="tight")
plt.close(fig)

# %% 7. Checks (the tests run this file): the numbers are what the cells claim
assert abs(res["ship.psi_deg"][-1] - 20.0) < 2.0, "heading_pid settles near 20 deg"
assert 2.0 < m["advance_L"] < 6.0, "the Mariner's advance is a few ship lengths"
assert list(sw["status"]) == ["ok"] * 4 and np.all(np.isfinite(sw["cost.iae_heading"]))
assert abs(py_res["ship.psi_deg"][-1] - 20.0) < 3.0, "the PD law brings the ship near 20 deg"
assert py_res["pd.error_deg"][0] == 0.0 and py_res["pd.error_deg"].max() > 15
print("walkthrough: done; figures in", OUT)
