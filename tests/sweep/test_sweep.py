#!/usr/bin/env python3
"""helmsman sweep end to end (tests/sweep): the thesis studies against their single runs,
1 thread vs 2 threads vs 2 MPI ranks (identical rows but the wall time), resume after
--stop-after and after SIGKILL (one row per case, identical table), a changed sweep refused,
bad sweep files reported at file:line:col, optimize --restarts on threads and ranks, and
sweeps over a manoeuvre and over an optimisation file. Standard library only (Debian's python3).

  test_sweep.py HELMSMAN [MPIRUN]
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
HELMSMAN = os.path.abspath(sys.argv[1])
MPIRUN = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else shutil.which("mpirun")
TMP = tempfile.mkdtemp(prefix="helmsman_sweep_test_")
passed, failed = 0, 0


def check(name, cond, detail=""):
    global passed, failed
    if cond:
        passed += 1
        print("ok   " + name)
    else:
        failed += 1
        print("FAIL " + name + ("\n     " + detail if detail else ""))


def sweep(path, out, *extra, ok_codes=(0,)):
    p = subprocess.run([HELMSMAN, "sweep", path, "--out", out, "-q"] + list(extra), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, cwd=TOP, timeout=600)
    if p.returncode not in ok_codes:
        raise RuntimeError("sweep %s failed (%d): %s%s" % (path, p.returncode, p.stdout, p.stderr))
    return p


def rows(out):
    """results.csv rows without the wall time (the last column)."""
    with open(os.path.join(out, "results.csv")) as f:
        return [line.rstrip("\n").rsplit(",", 1)[0] for line in f]


def close(a, b, rel=1e-9):
    a, b = float(a), float(b)
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-12)


# 1. Table III-3: each case equals its single run (the CSV holds 10 significant digits).
t3 = os.path.join(TMP, "t3")
sweep("configs/sweeps/table_III_3.yaml", t3)
res = list(csv.DictReader(open(os.path.join(t3, "results.csv"))))
check("table III-3: six cases, all ok", len(res) == 6 and all(r["status"] == "ok" for r in res))
for i in range(6):
    run = os.path.join(TMP, "run%d" % (i + 1))
    subprocess.run([HELMSMAN, "run", "configs/uhrin1976/program06_table_III_3_run%d.yaml" % (i + 1), "--out", run, "-q"],
                   cwd=TOP, check=True, stdout=subprocess.DEVNULL)
    last = list(csv.DictReader(open(os.path.join(run, "timeseries.csv"))))[-1]
    for c in ("rel.A.B.ADX", "rel.A.B.ADY", "B.psi_deg", "B.u"):
        check("table III-3 case %d %s = run %d" % (i, c, i + 1), close(res[i]["final." + c], last[c]),
              "%s vs %s" % (res[i]["final." + c], last[c]))

# 2. Program #7 grid: the sea-state files of the thesis are cases of it.
p7 = os.path.join(TMP, "p7t2")
sweep("configs/sweeps/program07_sea_states.yaml", p7, "--threads", "2")
res = list(csv.DictReader(open(os.path.join(p7, "results.csv"))))
for r in res:
    wl, wd, wf = float(r["vessels[1].forces[0].WL"]), float(r["vessels[1].forces[0].WD_deg"]), float(r["vessels[1].forces[0].WFMA"])
    name = "program07_sea_WL%sp%d_WD%s15_WFMA0p%s.yaml" % (int(wl), round(10 * (wl - int(wl))), "m" if wd < 0 else "p",
                                                            "05685" if wf < 0.1 else "1137")
    f = os.path.join(TOP, "configs/uhrin1976", name)
    if not os.path.exists(f):
        continue
    run = os.path.join(TMP, name)
    subprocess.run([HELMSMAN, "run", f, "--out", run, "-q"], cwd=TOP, check=True, stdout=subprocess.DEVNULL)
    last = list(csv.DictReader(open(os.path.join(run, "timeseries.csv"))))[-1]
    check("program 7 %s ADY = single run" % name, close(r["final.rel.A.B.ADY"], last["rel.A.B.ADY"]))

# 3. 1 thread == 2 threads == 2 MPI ranks, byte for byte but the wall time.
p71 = os.path.join(TMP, "p7t1")
sweep("configs/sweeps/program07_sea_states.yaml", p71, "--threads", "1")
check("program 7: 1 thread == 2 threads", rows(p71) == rows(p7))
if MPIRUN:
    pm = os.path.join(TMP, "p7mpi")
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "sweep",
                        "configs/sweeps/program07_sea_states.yaml", "--out", pm, "-q"], cwd=TOP, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, timeout=600)
    check("mpirun -n 2 exits 0", p.returncode == 0, p.stderr[-2000:])
    if p.returncode == 0:
        check("program 7: 2 MPI ranks == 1 thread", rows(pm) == rows(p71))
        journals = os.listdir(os.path.join(pm, "journal"))
        check("two ranks wrote journals", sum(j.startswith("rank") for j in journals) == 2, str(journals))
else:
    print("skip MPI: no mpirun")

# 4. Resume after --stop-after (exit 130), then to the same table as an uninterrupted run.
mc_full = os.path.join(TMP, "rob_full")
sweep("configs/sweeps/ras_robustness_map.yaml", mc_full, "--threads", "2")
part = os.path.join(TMP, "rob_part")
p = sweep("configs/sweeps/ras_robustness_map.yaml", part, "--threads", "1", "--stop-after", "5", ok_codes=(130,))
check("stopped early: exit 130 and a partial table", p.returncode == 130 and len(rows(part)) == 1 + 5)
sweep("configs/sweeps/ras_robustness_map.yaml", part, "--threads", "2")
check("resumed: the same table as the uninterrupted run", rows(part) == rows(mc_full))

# 5. SIGKILL in the middle, then resume: one row per case, identical table.
killed = os.path.join(TMP, "rob_killed")
proc = subprocess.Popen([HELMSMAN, "sweep", "configs/sweeps/ras_robustness_map.yaml", "--out", killed, "-q", "--threads", "1"],
                        cwd=TOP, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
jdir = os.path.join(killed, "journal")
deadline = time.time() + 120
while time.time() < deadline:
    n = 0
    if os.path.isdir(jdir):
        for j in os.listdir(jdir):
            if j.endswith(".csv"):
                n += sum(1 for _ in open(os.path.join(jdir, j)))
    if n >= 7 or proc.poll() is not None:
        break
    time.sleep(0.01)
proc.send_signal(signal.SIGKILL)
proc.wait()
check("killed before the end", not os.path.exists(os.path.join(killed, "results.csv")))
sweep("configs/sweeps/ras_robustness_map.yaml", killed, "--threads", "2")
r = rows(killed)
idx = [line.split(",", 1)[0] for line in r[1:]]
check("after SIGKILL: one row per case", idx == [str(i) for i in range(42)], str(idx[:10]))
check("after SIGKILL: the same table", r == rows(mc_full))

# 6. A changed sweep file is refused for an existing journal.
changed = os.path.join(TMP, "changed.yaml")
with open(os.path.join(TOP, "configs/sweeps/ras_robustness_map.yaml")) as f:
    text = f.read().replace("[2.0, 3.0,", "[2.5, 3.0,")
with open(changed, "w") as f:
    f.write(text.replace("../uhrin1976/", os.path.join(TOP, "configs/uhrin1976") + "/"))
p = subprocess.run([HELMSMAN, "sweep", changed, "--out", part, "-q"], cwd=TOP, stdout=subprocess.PIPE,
                   stderr=subprocess.PIPE, text=True)
check("changed sweep refused (exit 1, reason)", p.returncode == 1 and "changed since" in p.stderr, p.stderr)

# 7. Bad sweep files: file:line:col errors, exit 1, no output directory.
bad = {
    "unknown key": ("sweep: b\nscenario: %s\ndesign: {type: grid, parameters: {time.dt_T: [0.04]}}\nmetrics: {final: [A.x_L]}\nsed: 1\n",
                    ":5:1: error: "),
    "bad design type": ("sweep: b\nscenario: %s\ndesign: {type: gird}\nmetrics: {final: [A.x_L]}\n", ":3:16: error: design.type"),
    "no such column": ("sweep: b\nscenario: %s\ndesign: {type: grid, parameters: {time.dt_T: [0.04]}}\nmetrics: {final: [A.nosuch]}\n",
                       ":4:19: error: metrics.final[0]: the scenario records no column 'A.nosuch'"),
    "not a --set path": ("sweep: b\nscenario: %s\ndesign:\n  type: grid\n  parameters:\n    vessels[0].nosuch: [1]\nmetrics: {final: [A.x_L]}\n",
                         ":4:3: error: design: case 0 does not load"),
    "empty grid values": ("sweep: b\nscenario: %s\ndesign: {type: grid, parameters: {time.dt_T: []}}\nmetrics: {final: [A.x_L]}\n",
                          "error: design.parameters.time.dt_T: is empty"),
    "alias bomb": ("a: &a [x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\nc: &c [*b, *b, *b, *b, *b, *b, *b, *b]\n"
                   "d: &d [*c, *c, *c, *c, *c, *c, *c, *c]\ne: [*d, *d, *d, *d, *d, *d, *d, *d]\nsweep: b\nscenario: %s\n", "error"),
}
ref = os.path.join(TOP, "configs/uhrin1976/reference_turn.yaml")
for name, (text, expect) in bad.items():
    f = os.path.join(TMP, "bad.yaml")
    with open(f, "w") as fh:
        fh.write(text % ref)
    out = os.path.join(TMP, "bad_out")
    p = subprocess.run([HELMSMAN, "sweep", f, "--out", out, "-q"], cwd=TOP, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=30)
    check("bad sweep file (%s): exit 1 with '%s'" % (name, expect), p.returncode == 1 and expect in p.stderr, p.stderr)
    check("bad sweep file (%s): no output" % name, not os.path.exists(out))

# 8. optimize --restarts: restart 0 is the plain run from the file's start; the seeded starts
# are the same on every call; best.json takes the best and states the spread.
import json
single = os.path.join(TMP, "opt1")
subprocess.run([HELMSMAN, "optimize", "configs/optimize/fec_speed.yaml", "--out", single, "-q"], cwd=TOP, check=True)
multi = [os.path.join(TMP, "optr%d" % k) for k in range(2)]
for d in multi:
    subprocess.run([HELMSMAN, "optimize", "configs/optimize/fec_speed.yaml", "--out", d, "--restarts", "3", "-q"], cwd=TOP,
                   check=True, stderr=subprocess.DEVNULL)
one = json.load(open(os.path.join(single, "best.json")))
rs = list(csv.DictReader(open(os.path.join(multi[0], "restarts.csv"))))
check("restarts: 3 rows", len(rs) == 3)
check("restart 0 = the single run's cost", close(rs[0]["cost"], one["cost"], 1e-12), "%s vs %s" % (rs[0]["cost"], one["cost"]))
check("restarts: the same starts and optima on every call",
      open(os.path.join(multi[0], "restarts.csv")).read() == open(os.path.join(multi[1], "restarts.csv")).read())
best = json.load(open(os.path.join(multi[0], "best.json")))
check("restarts: best.json has the minimum cost and the spread",
      close(best["cost"], min(float(r["cost"]) for r in rs), 1e-15) and best["spread"]["cost"]["max"] >= best["cost"])

# 9. restarts through the sweep engine: 1 thread, 2 threads and 2 MPI ranks give the same
# restarts.csv, byte for byte (it has no wall time).
rdirs = {}
for t in ("1", "2"):
    rdirs[t] = os.path.join(TMP, "restarts_t" + t)
    subprocess.run([HELMSMAN, "optimize", "configs/optimize/fec_speed.yaml", "--out", rdirs[t], "--restarts", "4",
                    "--threads", t, "-q"], cwd=TOP, check=True, stderr=subprocess.DEVNULL)
text = {t: open(os.path.join(d, "restarts.csv")).read() for t, d in rdirs.items()}
check("restarts: 4 rows", text["1"].count("\n") == 5, text["1"])
check("restarts: 1 thread == 2 threads", text["1"] == text["2"])
check("restarts on 1 thread: restart 0 = the single run's cost",
      close(list(csv.DictReader(open(os.path.join(rdirs["1"], "restarts.csv"))))[0]["cost"], one["cost"], 1e-15))
if MPIRUN:
    rm = os.path.join(TMP, "restarts_mpi")
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "optimize",
                        "configs/optimize/fec_speed.yaml", "--out", rm, "--restarts", "4", "-q"], cwd=TOP,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    check("restarts under mpirun -n 2 exit 0", p.returncode == 0, p.stderr[-2000:])
    if p.returncode == 0:
        check("restarts: 2 MPI ranks == 1 thread", open(os.path.join(rm, "restarts.csv")).read() == text["1"])
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "optimize",
                        "configs/optimize/fec_speed.yaml", "--out", os.path.join(TMP, "opt_mpi1"), "-q"], cwd=TOP,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    check("optimize under mpirun without --restarts: refused", p.returncode != 0 and "--restarts" in p.stderr, p.stderr)

# 10. A manoeuvre base: the turning circle of helmsman manoeuvre per case; at 35 deg (the
# Mariner's stops hold it at 30) the metrics of `helmsman manoeuvre` itself (its summary.json
# has 10 significant digits), and the columns of the scenario-file sweep it replaced, exactly.
tm = os.path.join(TMP, "turning_mariner")
sweep("configs/sweeps/turning_rudder_mariner.yaml", tm, "--threads", "2")
res = list(csv.DictReader(open(os.path.join(tm, "results.csv"))))
check("manoeuvre sweep: 7 cases, all ok", len(res) == 7 and all(r["status"] == "ok" for r in res))
man = os.path.join(TMP, "manoeuvre_mariner")
subprocess.run([HELMSMAN, "manoeuvre", "hulls/mariner/mariner.yaml", "--type", "turning_circle", "--side", "starboard",
                "--no-plots", "--out", man, "-q"], cwd=TOP, check=True, stdout=subprocess.DEVNULL)
mm = json.load(open(os.path.join(man, "turning_circle", "summary.json")))["metrics"]
for k, j in (("advance_L", "advance_L"), ("transfer_L", "transfer_L"), ("tactical_diameter_L", "tactical_diameter_L"),
             ("steady_diameter_L", "steady_diameter_L"), ("speed_loss", "speed_loss"), ("drift_deg", "drift_angle_deg")):
    check("manoeuvre sweep 35 deg %s = helmsman manoeuvre" % k, close(res[-1]["manoeuvre." + k], mm[j], 1e-9),
          "%s vs %s" % (res[-1]["manoeuvre." + k], mm[j]))
check("manoeuvre sweep: IMO criteria failed at 35 deg = helmsman manoeuvre",
      float(res[-1]["manoeuvre.imo_failed"]) == sum(not c["pass"] for c in
                                                     json.load(open(os.path.join(man, "turning_circle", "summary.json")))["imo"].values()))
check("manoeuvre sweep: the tactical diameter falls with the rudder angle (5 -> 30 deg)",
      all(float(a["manoeuvre.tactical_diameter_L"]) > float(b["manoeuvre.tactical_diameter_L"])
          for a, b in zip(res[:5], res[1:6])))
old_file = os.path.join(TMP, "turning_old.yaml")
with open(old_file, "w") as f:
    f.write("sweep: turning_old\nscenario: %s\ndesign:\n  type: grid\n  parameters:\n"
            "    guidance[0].rudder_deg: [5, 10, 15, 20, 25, 30, 35]\nmetrics:\n  final: [ship.u, ship.r]\n"
            "  max_abs: [ship.y_L, ship.x_L]\n" % os.path.join(TOP, "configs/manoeuvres/mariner_turning_circle_35.yaml"))
to = os.path.join(TMP, "turning_old")
sweep(old_file, to, "--threads", "2")
old = list(csv.DictReader(open(os.path.join(to, "results.csv"))))
cols = ("final.ship.u", "final.ship.r", "max_abs.ship.y_L", "max_abs.ship.x_L")
check("manoeuvre sweep = the scenario-file sweep it replaced (the Mariner is symmetric: no trim)",
      [[r[c] for c in cols] for r in res] == [[r[c] for c in cols] for r in old])
if MPIRUN:
    pm = os.path.join(TMP, "turning_mpi")
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "sweep",
                        "configs/sweeps/turning_rudder_mariner.yaml", "--out", pm, "-q"], cwd=TOP,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    check("manoeuvre sweep: 2 MPI ranks == 2 threads", p.returncode == 0 and rows(pm) == rows(tm), p.stderr[-2000:])

# 11. An optimisation base: every case runs the optimisation; the SPD02 = 1.5 case is the
# optimisation file as it is, so its optimum is the single run's, bit for bit.
fo = os.path.join(TMP, "fec_sweep")
sweep("configs/sweeps/fec_sw_over_spd02.yaml", fo, "--threads", "2")
res = list(csv.DictReader(open(os.path.join(fo, "results.csv"))))
check("optimisation sweep: 9 cases, all ok, columns best.SW, cost, evaluations",
      len(res) == 9 and all(r["status"] == "ok" for r in res) and "best.SW" in res[0] and "evaluations" in res[0])
c15 = [r for r in res if r["guidance[0].SPD02"] == "1.5"][0]
check("optimisation sweep SPD02 1.5 = helmsman optimize fec_speed.yaml",
      float(c15["best.SW"]) == one["best"]["SW"] and float(c15["cost"]) == one["cost"]
      and int(c15["evaluations"]) == one["evaluations"], "%s %s vs %s" % (c15["best.SW"], c15["cost"], one))
check("optimisation sweep: the cost falls as SPD02 rises (the approach is faster)",
      all(float(a["cost"]) > float(b["cost"]) for a, b in zip(res, res[1:])))
if MPIRUN:
    pm = os.path.join(TMP, "fec_mpi")
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "sweep",
                        "configs/sweeps/fec_sw_over_spd02.yaml", "--out", pm, "-q"], cwd=TOP,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    check("optimisation sweep: 2 MPI ranks == 2 threads", p.returncode == 0 and rows(pm) == rows(fo), p.stderr[-2000:])

# 12. Bad sweep files with the new bases: file:line:col, exit 1, no output.
hull = os.path.join(TOP, "hulls/mariner/mariner.yaml")
opt = os.path.join(TOP, "configs/optimize/fec_speed.yaml")
grid = 'design: {type: grid, parameters: {"guidance[0].rudder_deg": [10]}}\n'
bad = {
    "no base": ("sweep: b\n" + grid + "metrics: {final: [ship.u]}\n", "bad.yaml:1:1: error: (top level): names no base"),
    "two bases": ("sweep: b\nscenario: %s\nmanoeuvre: {hull: %s, type: turning_circle}\n" % (ref, hull) + grid
                  + "metrics: {final: [ship.u]}\n", "bad.yaml:2:11: error: scenario: names more than one base"),
    "manoeuvre type": ("sweep: b\nmanoeuvre: {hull: %s, type: turning}\n" % hull + grid + "metrics: {final: [ship.u]}\n",
                       "error: manoeuvre.type: 'turning' is not a valid choice; allowed: turning_circle, zigzag_10_10"),
    "manoeuvre key": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle, sied: port}\n" % hull + grid
                      + "metrics: {manoeuvre: [T90]}\n", "error: manoeuvre: key 'sied' is not a parameter; did you mean 'side'?"),
    "manoeuvre hull": ("sweep: b\nmanoeuvre: {hull: nosuch.yaml, type: turning_circle}\n" + grid
                       + "metrics: {manoeuvre: [T90]}\n", "bad.yaml:2:19: error: manoeuvre.hull: file '"),
    "manoeuvre sample_T": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle, sample_T: 0.03}\n" % hull + grid
                           + "metrics: {manoeuvre: [T90]}\n", "error: manoeuvre.sample_T: must be a whole number (>= 1) of dt_T steps"),
    "manoeuvre propeller_speed": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle, propeller_speed: 10}\n" % hull + grid
                                  + "metrics: {manoeuvre: [T90]}\n", "error: manoeuvre.propeller_speed: the hull"),
    "manoeuvre metric": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle}\n" % hull + grid
                         + "metrics: {manoeuvre: [tactical_diameter]}\n",
                         "bad.yaml:4:23: error: metrics.manoeuvre[0]: 'tactical_diameter' is not a metric of turning_circle; one of advance_L"),
    "zig-zag metric of a turn": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle}\n" % hull + grid
                                 + "metrics: {manoeuvre: [first_overshoot_deg]}\n", "is not a metric of turning_circle"),
    "manoeuvre metrics without a manoeuvre": ("sweep: b\nscenario: %s\n" % ref + grid + "metrics: {manoeuvre: [T90]}\n",
                                              "bad.yaml:4:22: error: metrics.manoeuvre: manoeuvre metrics need a manoeuvre base"),
    "manoeuvre design key": ("sweep: b\nmanoeuvre: {hull: %s, type: turning_circle}\n" % hull
                             + 'design: {type: grid, parameters: {"guidance[0].rudder": [10]}}\nmetrics: {manoeuvre: [T90]}\n',
                             "bad.yaml:3:9: error: design: case 0 does not load"),
    "optimisation with metrics": ("sweep: b\noptimization: %s\n" % opt
                                  + 'design: {type: grid, parameters: {"guidance[0].SPD02": [1.5]}}\nmetrics: {final: [A.x_L]}\n',
                                  "bad.yaml:4:10: error: metrics: an optimisation sweep records the optimum"),
    "optimisation design key": ("sweep: b\noptimization: %s\n" % opt
                                + 'design: {type: grid, parameters: {"guidance[0].SPD03": [1.5]}}\n',
                                "bad.yaml:3:9: error: design: case 0 does not load"),
    "optimisation file": ("sweep: b\noptimization: nosuch.yaml\n" + grid,
                          "bad.yaml:2:15: error: optimization: file '"),
}
for name, (text, expect) in bad.items():
    f = os.path.join(TMP, "bad.yaml")
    with open(f, "w") as fh:
        fh.write(text)
    out = os.path.join(TMP, "bad_out")
    p = subprocess.run([HELMSMAN, "sweep", f, "--out", out, "-q"], cwd=TMP, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=60)
    check("bad sweep file (%s): exit 1 with '%s'" % (name, expect), p.returncode == 1 and expect in p.stderr, p.stderr)
    check("bad sweep file (%s): no output" % name, not os.path.exists(out))

shutil.rmtree(TMP, ignore_errors=True)
print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
