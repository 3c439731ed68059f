#!/usr/bin/python3
"""HDF5 output, column selection and decimation end to end (tests/output; issue 11 item 3,
issue 12 item 2): a run's timeseries.h5 holds exactly the doubles of its timeseries.csv;
--columns selects by glob, time.record_every decimates, both formats; bad patterns, formats
and sweep keys fail at file:line:col with no output; tools/plot draws from an .h5; a sweep's
results.h5 equals its results.csv, and its per-case series (series.h5 or series/case_<i>.csv)
equal the single runs of those cases, across a resume and under 2 MPI ranks.

  test_output.py HELMSMAN [MPIRUN]
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
HELMSMAN = os.path.abspath(sys.argv[1])
MPIRUN = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else shutil.which("mpirun")
PLOT = os.path.join(TOP, "tools", "plot")
TMP = tempfile.mkdtemp(prefix="helmsman_output_test_")
SCENARIO = "configs/uhrin1976/reference_turn.yaml"  # 1125 RK4 steps, 14 columns, record_every 5
passed, failed = 0, 0


def check(name, cond, detail=""):
    global passed, failed
    if cond:
        passed += 1
        print("ok   " + name)
    else:
        failed += 1
        print("FAIL " + name + ("\n     " + str(detail) if detail else ""))


def helmsman(*args, ok_codes=(0,)):
    p = subprocess.run([HELMSMAN] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       cwd=TOP, timeout=600)
    if p.returncode not in ok_codes:
        raise RuntimeError("helmsman %s failed (%d): %s%s" % (" ".join(args), p.returncode, p.stdout, p.stderr))
    return p


def read_csv(path):
    """{column: float64 array} in header order; float() of the shortest round-trip text is exact."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {h: np.array([float(r[j]) for r in rows[1:]]) for j, h in enumerate(rows[0])}


def read_h5(path, group="/"):
    with h5py.File(path, "r") as f:
        g = f[group]
        return {str(n): g[n][...] for n in g.attrs["columns"]}


def same_bits(a, b):
    """Equal as doubles bit for bit (NaN included): the round trip loses nothing."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def same_columns(a, b):
    return list(a) == list(b) and all(same_bits(a[k], b[k]) for k in a)


# 1. Round trip: the .h5 columns are the .csv columns, same names, order and doubles.
csv_dir, h5_dir = os.path.join(TMP, "rt_csv"), os.path.join(TMP, "rt_h5")
helmsman("run", SCENARIO, "--out", csv_dir, "-q")
helmsman("run", SCENARIO, "--out", h5_dir, "--format", "hdf5", "-q")
full = read_csv(os.path.join(csv_dir, "timeseries.csv"))
h5 = read_h5(os.path.join(h5_dir, "timeseries.h5"))
check("hdf5 run: no timeseries.csv beside timeseries.h5", not os.path.exists(os.path.join(h5_dir, "timeseries.csv")))
check("hdf5 run: 226 rows (1125 steps, every 5th and the last) in 14 columns",
      len(h5) == 14 and len(h5["t_s"]) == 226, (len(h5), len(h5["t_s"])))
check("hdf5 = csv: the same columns in the same order, bit for bit", same_columns(full, h5))
check("hdf5 run: summary.json identical to the csv run's but for the wall time",
      [l for l in open(os.path.join(csv_dir, "summary.json")) if "wall_time" not in l]
      == [l for l in open(os.path.join(h5_dir, "summary.json")) if "wall_time" not in l])
with h5py.File(os.path.join(h5_dir, "timeseries.h5"), "r") as f:
    units = {n: f[n].attrs.get("units") for n in f.attrs["columns"]}
    check("units attributes: t_s s, A.x_L L, A.psi_deg deg, A.u u1, A.r rad/T, A.speed_kt kn",
          (units["t_s"], units["A.x_L"], units["A.psi_deg"], units["A.u"], units["A.r"], units["A.speed_kt"])
          == ("s", "L", "deg", "u1", "rad/T", "kn"), units)
    check("units attribute of a command channel from its declaration: A.cmd.rudder_deg deg",
          units["A.cmd.rudder_deg"] == "deg", units)
    d = f["A.psi_deg"]
    check("datasets chunked, shuffled and deflate-compressed",
          d.chunks is not None and d.compression == "gzip" and d.shuffle, (d.chunks, d.compression, d.shuffle))
    check("file attributes: scenario, scenario_file, the scenario's YAML and the version",
          f.attrs["scenario"] == "reference_turn" and f.attrs["scenario_file"] == SCENARIO
          and f.attrs["scenario_yaml"] == open(os.path.join(TOP, SCENARIO)).read()
          and len(f.attrs["helmsman_version"].split(".")) == 3, dict(f.attrs))

# 2. Column selection (recorded order kept) and decimation, in both formats.
for fmt, name in (("csv", "timeseries.csv"), ("hdf5", "timeseries.h5")):
    out = os.path.join(TMP, "sel_" + fmt)
    helmsman("run", SCENARIO, "--out", out, "--format", fmt, "--columns", "A.*_deg,t_s", "-q")
    got = read_csv(os.path.join(out, name)) if fmt == "csv" else read_h5(os.path.join(out, name))
    want = ["t_s", "A.psi_deg", "A.rudder_deg", "A.cmd.rudder_deg", "A.rudder_servo.delta_deg",
            "A.rudder_servo.command_limited_deg"]
    check("%s --columns 'A.*_deg,t_s': those 6 columns in recorded order" % fmt, list(got) == want, list(got))
    check("%s --columns: the values of the full run" % fmt, all(same_bits(got[k], full[k]) for k in want))
    out = os.path.join(TMP, "dec_" + fmt)
    helmsman("run", SCENARIO, "--out", out, "--format", fmt, "--set", "time.record_every=25", "--columns", "t_s,A.y_L",
             "-q")
    got = read_csv(os.path.join(out, name)) if fmt == "csv" else read_h5(os.path.join(out, name))
    # 1125 steps: rows at steps 0, 25, ..., 1125 (46 rows), i.e. every 5th row of the record_every 5 run
    check("%s record_every 25: 46 rows, every 5th row of the record_every 5 run" % fmt,
          same_bits(got["t_s"], full["t_s"][::5]) and same_bits(got["A.y_L"], full["A.y_L"][::5]), len(got["t_s"]))

# 3. Bad input: file:line:col-style errors, exit status, no output directory.
bad = [
    (["--columns", "A.*,zz*"], 1, "--columns:1:5: error: columns: 'zz*' matches no recorded column"),
    (["--columns", "A.x_L,,t_s"], 1, "--columns:1:7: error: columns: an empty pattern"),
    (["--columns", "A.x_L", "--format", "hdf5", "--set", "time.record_every=0"], 1, "time.record_every: must be >= 1"),
    (["--format", "xml"], 2, "--format xml: give csv"),
]
for args, code, expect in bad:
    out = os.path.join(TMP, "bad_run")
    p = helmsman("run", SCENARIO, "--out", out, *args, ok_codes=(0, 1, 2))
    check("bad run %s: exit %d with '%s'" % (" ".join(args), code, expect),
          p.returncode == code and expect in p.stderr, (p.returncode, p.stderr[:300]))
    check("bad run %s: no output" % " ".join(args), not os.path.exists(out))

# A run that fails after 45,101 steps (five blocks of 8192 rows already appended by the HDF5
# writer thread) leaves no file and no directory.
out = os.path.join(TMP, "blow_up")
p = helmsman("run", SCENARIO, "--out", out, "--format", "hdf5", "--set", "time.record_every=1", "--set", "time.dt_T=0.001",
             "--set", "time.t_end_T=1000", "--set", "time.blowup_limit=50", ok_codes=(0, 1))
check("hdf5 run failing at step 45101: exit 1, numerical error", p.returncode == 1 and "step 45101" in p.stderr,
      p.stderr[:300])
check("hdf5 run failing at step 45101: no output directory, no temporary file",
      not os.path.exists(out) and not [n for n in os.listdir(TMP) if ".tmp." in n])

# 4. tools/plot draws from a timeseries.h5 (a directory, or the file itself).
for target in (h5_dir, os.path.join(h5_dir, "timeseries.h5")):
    for png in ("geographic.png", "yaw.png", "rudder.png"):
        if os.path.exists(os.path.join(h5_dir, png)):
            os.remove(os.path.join(h5_dir, png))
    p = subprocess.run(["/usr/bin/python3", PLOT, target], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg"), timeout=300)
    pngs = [os.path.join(h5_dir, n) for n in ("geographic.png", "yaw.png", "rudder.png")]
    check("tools/plot %s: exit 0, geographic/yaw/rudder PNGs" % os.path.basename(target),
          p.returncode == 0 and all(os.path.exists(n) and open(n, "rb").read(8) == b"\x89PNG\r\n\x1a\n" for n in pngs),
          p.stderr[-500:])

# 5. Sweeps: results.h5 = results.csv; per-case series, limited, decimated, resumable.
def sweep_file(path, extra):
    with open(path, "w") as f:
        f.write("sweep: out_test\nscenario: %s\n" % os.path.join(TOP, SCENARIO))
        f.write("design:\n  type: grid\n  parameters:\n    events[0].value: [2.0, 5.0, 8.0, -5.0]\n")
        f.write("metrics: {final: [A.psi_deg, A.y_L], max_abs: [A.rudder_deg]}\n" + extra)


def results(out):
    with open(os.path.join(out, "results.csv"), newline="") as f:
        return list(csv.reader(f))


series_key = "series: {every: 4, columns: ['A.*_L', t_s], max_cases: 3}\n"
sw = os.path.join(TMP, "sweep_h5.yaml")
sweep_file(sw, "format: hdf5\n" + series_key)
sw_out = os.path.join(TMP, "sw_h5")
p = helmsman("sweep", sw, "--out", sw_out, "--threads", "2", "--stop-after", "2", "-q", ok_codes=(130,))
helmsman("sweep", sw, "--out", sw_out, "--threads", "2", "-q")  # resumes: the other two cases
rows = results(sw_out)
check("sweep: results.csv has 4 cases, all ok", len(rows) == 5 and all(r[-3] == "ok" for r in rows[1:]), rows)
with h5py.File(os.path.join(sw_out, "results.h5"), "r") as f:
    names = [str(n) for n in f.attrs["columns"]]
    check("results.h5: the columns of results.csv, in order", names == rows[0], names)
    ok = True
    for j, n in enumerate(names):
        v = f[n][...]
        for i, r in enumerate(rows[1:]):
            if v.dtype.kind == "f":
                ok = ok and same_bits([v[i]], [float(r[j])])
            else:
                ok = ok and (v[i].decode() if isinstance(v[i], bytes) else str(v[i])) == r[j]
    check("results.h5: every value equals results.csv (numbers bit for bit, status and reason as text)", ok)
    check("results.h5: numeric columns are float64, status is text",
          f["final.A.psi_deg"].dtype == np.float64 and f["status"].dtype.kind == "O", f["status"].dtype)
with h5py.File(os.path.join(sw_out, "series.h5"), "r") as f:
    groups = sorted(f.keys())
    check("series.h5: max_cases 3 -> groups case_0, case_1, case_2", groups == ["case_0", "case_1", "case_2"], groups)
    ok = True
    for i, value in enumerate(["2.0", "5.0", "8.0"]):
        single = os.path.join(TMP, "single%d" % i)
        helmsman("run", SCENARIO, "--out", single, "--set", "events[0].value=" + value, "-q")
        s = read_csv(os.path.join(single, "timeseries.csv"))
        g = read_h5(os.path.join(sw_out, "series.h5"), "case_%d" % i)
        ok = ok and list(g) == ["t_s", "A.x_L", "A.y_L"]
        last = len(s["t_s"]) - 1  # every 4th recorded row and the last
        idx = sorted(set(range(0, last + 1, 4)) | {last})
        ok = ok and all(same_bits(g[k], s[k][idx]) for k in g)
        ok = ok and "events[0].value=" + value in f["case_%d" % i].attrs["overrides"]
    check("series.h5: each case's t_s, A.x_L, A.y_L = its single run, every 4th row and the last, "
          "across the resume", ok)

sw2 = os.path.join(TMP, "sweep_csv.yaml")
sweep_file(sw2, series_key)
sw2_out = os.path.join(TMP, "sw_csv")
helmsman("sweep", sw2, "--out", sw2_out, "--threads", "1", "-q")
check("csv sweep: no results.h5 or series.h5", not os.path.exists(os.path.join(sw2_out, "results.h5"))
      and not os.path.exists(os.path.join(sw2_out, "series.h5")))
files = sorted(os.listdir(os.path.join(sw2_out, "series")))
check("csv sweep: series/case_0.csv .. case_2.csv", files == ["case_0.csv", "case_1.csv", "case_2.csv"], files)
check("csv sweep: series/case_1.csv = series.h5 case_1",
      same_columns(read_csv(os.path.join(sw2_out, "series", "case_1.csv")),
                   read_h5(os.path.join(sw_out, "series.h5"), "case_1")))
check("csv sweep: results.csv rows = the hdf5 sweep's (but the wall time)",
      [r[:-1] for r in results(sw2_out)] == [r[:-1] for r in rows])
sw3_out = os.path.join(TMP, "sw_csv_opt")
helmsman("sweep", sw2, "--out", sw3_out, "--format", "hdf5", "-q")
check("--format hdf5 on a csv sweep file: results.h5 and series.h5",
      os.path.exists(os.path.join(sw3_out, "results.h5")) and os.path.exists(os.path.join(sw3_out, "series.h5")))

if MPIRUN:
    mpi_out = os.path.join(TMP, "sw_mpi")
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "2", HELMSMAN, "sweep", sw, "--out",
                        mpi_out, "-q"], cwd=TOP, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    check("mpirun -n 2 sweep with series: exit 0", p.returncode == 0, p.stderr[-1000:])
    if p.returncode == 0:
        check("mpirun -n 2: series.h5 = the threaded run's",
              all(same_columns(read_h5(os.path.join(mpi_out, "series.h5"), "case_%d" % i),
                               read_h5(os.path.join(sw_out, "series.h5"), "case_%d" % i)) for i in range(3)))
        check("mpirun -n 2: results rows = the threaded run's (but the wall time)",
              [r[:-1] for r in results(mpi_out)] == [r[:-1] for r in rows])
else:
    print("skip mpirun: not found")

# Bad sweep keys: file:line:col, exit 1, no output.
bad_sweeps = {
    "series pattern matching nothing": ("series: {columns: [A.x_L, 'zz*']}\n", ":8:27: error: series.columns[1]: 'zz*' matches no recorded column"),
    "series every 0": ("series: {every: 0}\n", ":8:17: error: series.every"),
    "series unknown key": ("series: {evry: 2}\n", ":8:10: error: series: key 'evry' is not a parameter"),
    "format xml": ("format: xml\n", ":8:9: error: format: 'xml' is not a valid choice"),
}
for name, (extra, expect) in bad_sweeps.items():
    f = os.path.join(TMP, "bad_sweep.yaml")
    sweep_file(f, extra)
    out = os.path.join(TMP, "bad_sweep_out")
    p = helmsman("sweep", f, "--out", out, "-q", ok_codes=(0, 1, 2))
    check("bad sweep (%s): exit 1 with '%s'" % (name, expect), p.returncode == 1 and expect in p.stderr, p.stderr[:400])
    check("bad sweep (%s): no output" % name, not os.path.exists(out))

print("output: %d passed, %d failed" % (passed, failed))
if failed == 0:
    shutil.rmtree(TMP, ignore_errors=True)
sys.exit(1 if failed else 0)
