#!/usr/bin/python3
"""Self-test for tools/plot.  Run: /usr/bin/python3 tools/plot_lib/test_plot.py

Fabricates tiny run directories in a temp folder (two vessels, one turning),
runs tools/plot on them via subprocess and checks the results.  Exit code 0
if every check passes, 1 otherwise.
"""

import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.realpath(__file__))
PLOT = os.path.join(os.path.dirname(HERE), "plot")
PNG_SIG = b"\x89PNG\r\n\x1a\n"

FAILURES = []


def check(cond, what):
    print("%s: %s" % ("ok  " if cond else "FAIL", what))
    if not cond:
        FAILURES.append(what)
    return cond


def fabricate(run_dir, with_rel=True, with_interaction=True, drop=None, summary_ok=True):
    """A steams north at 15 kt; B starts astern-to-port, turns right onto 090."""
    os.makedirs(run_dir, exist_ok=True)
    L_m = 527.8 * 0.3048
    v15 = 15 * 1852.0 / 3600.0 / L_m  # ship lengths per second at 15 kt
    cols = ["t_s", "T"]
    for n in ("A", "B"):
        cols += ["%s.%s" % (n, f) for f in
                 ("x_L", "y_L", "psi_deg", "u", "v", "r", "rudder_deg", "speed_kt")]
    if with_rel:
        cols += ["rel.A.B.ADX", "rel.A.B.ADY"]
    if with_interaction:
        cols += ["slopes.B.Y", "slopes.B.N"]
    xa = ya = 0.0
    xb, yb = -3.0, -2.0
    rows = []
    dt = 1.0
    for i in range(301):
        t = i * dt
        psia = 0.0
        if t < 60:
            psib, rb, db = 0.0, 0.0, 0.0
        elif t < 150:
            psib, rb, db = (t - 60) * 1.0, 1.0, 20.0
        else:
            psib, rb, db = 90.0, 0.0, 0.0
        dx, dy = xb - xa, yb - ya
        c, s = math.cos(math.radians(psia)), math.sin(math.radians(psia))
        row = {
            "t_s": t, "T": t * v15,
            "A.x_L": xa, "A.y_L": ya, "A.psi_deg": psia, "A.u": 1.0, "A.v": 0.0,
            "A.r": 0.0, "A.rudder_deg": 0.0, "A.speed_kt": 15.0,
            "B.x_L": xb, "B.y_L": yb, "B.psi_deg": psib, "B.u": 0.9, "B.v": 0.0,
            "B.r": rb * 0.01, "B.rudder_deg": db, "B.speed_kt": 13.5,
            "rel.A.B.ADX": dx * c + dy * s, "rel.A.B.ADY": -dx * s + dy * c,
            "slopes.B.Y": 0.01 * math.sin(t / 30.0), "slopes.B.N": 0.002 * math.cos(t / 30.0),
        }
        rows.append([row[k] for k in cols])
        xa += v15 * dt
        xb += 0.9 * v15 * dt * math.cos(math.radians(psib))
        yb += 0.9 * v15 * dt * math.sin(math.radians(psib))
    keep = [j for j, k in enumerate(cols) if k != drop]
    with open(os.path.join(run_dir, "timeseries.csv"), "w") as fh:
        fh.write(",".join(cols[j] for j in keep) + "\n")
        for r in rows:
            fh.write(",".join("%.9g" % r[j] for j in keep) + "\n")
    summary = {
        "scenario": "selftest_turn",
        "reference_vessel": "A",
        "vessels": [
            {"name": "A", "length_L": 1.0, "beam_L": 0.144, "length_ft": 527.8},
            {"name": "B", "length_L": 1.0, "beam_L": 0.144, "length_ft": 527.8},
        ],
    }
    if summary_ok:
        with open(os.path.join(run_dir, "summary.json"), "w") as fh:
            json.dump(summary, fh)


def run(*args):
    p = subprocess.run([PLOT] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    return p.returncode, p.stdout, p.stderr


def check_pngs(out_dir, names, stdout):
    for n in names:
        path = os.path.join(out_dir, n)
        if not check(os.path.isfile(path), "%s exists" % n):
            continue
        size = os.path.getsize(path)
        with open(path, "rb") as fh:
            sig = fh.read(8)
        check(sig == PNG_SIG, "%s has PNG signature" % n)
        check(size > 10 * 1024, "%s is non-trivial (%d bytes > 10 kB)" % (n, size))
        check(("wrote %s" % path) in stdout, "stdout reports 'wrote %s'" % path)
        check(not os.path.exists(path + ".tmp"), "%s.tmp left behind" % n if os.path.exists(
            path + ".tmp") else "no %s.tmp left behind" % n)


def test_hull_orientation():
    sys.path.insert(0, HERE)
    import helmsman_plot as hp
    for psi, (dn, de) in ((0, (1, 0)), (90, (0, 1)), (180, (-1, 0)), (270, (0, -1))):
        north, east = hp.hull_outline(10.0, 20.0, psi, 1.0, 0.144)
        # The bow is the vertex farthest along the heading direction.
        k = max(range(len(north)), key=lambda i: (north[i] - 10) * dn + (east[i] - 20) * de)
        ok = abs(north[k] - (10 + 0.5 * dn)) < 1e-9 and abs(east[k] - (20 + 0.5 * de)) < 1e-9
        check(ok, "hull bow at psi=%d deg points (north,east)=(%d,%d)" % (psi, dn, de))
    north, east = hp.hull_outline(0.0, 0.0, 90, 1.0, 0.144)
    check(abs((max(north) - min(north)) - 0.144) < 1e-9 and abs((max(east) - min(east)) - 1.0)
          < 1e-9, "hull at psi=90 spans 1.0 east-west and beam 0.144 north-south")


def test_separation_axes():
    """compute_separation resolves B - A in A's heading axes (TRANS): x ahead, y to starboard."""
    sys.path.insert(0, HERE)
    import numpy as np
    import helmsman_plot as hp
    cols = {"A.x_L": np.array([0.0, 0.0]), "A.y_L": np.array([0.0, 0.0]),
            "A.psi_deg": np.array([90.0, 90.0]),          # A heads east
            "B.x_L": np.array([0.0, 1.0]), "B.y_L": np.array([1.0, 0.0])}
    rng, adx, ady = hp.compute_separation(cols, "A", "B")
    # B due east of an east-heading A: 1 L ahead; B due north: 1 L to port (ADY = -1).
    check(abs(adx[0] - 1.0) < 1e-12 and abs(ady[0]) < 1e-12, "B east of A heading east: ADX 1, ADY 0")
    check(abs(adx[1]) < 1e-12 and abs(ady[1] + 1.0) < 1e-12, "B north of A heading east: ADX 0, ADY -1")
    check(np.allclose(rng, [1.0, 1.0]), "range 1 L in both cases")


def main():
    test_hull_orientation()
    test_separation_axes()
    all_figs = ["geographic.png", "yaw.png", "rudder.png", "speed.png",
                "separation.png", "relative_track.png", "interaction.png"]
    with tempfile.TemporaryDirectory(prefix="helmsman_plot_test_") as tmp:
        # 1. full run, output into the run dir
        run1 = os.path.join(tmp, "run_full")
        fabricate(run1)
        rc, out, err = run(run1)
        check(rc == 0, "full run exits 0 (rc=%d, stderr=%r)" % (rc, err.strip()))
        check_pngs(run1, all_figs, out)

        # 2. no rel.* / interaction columns, --out elsewhere, --every 30
        run2 = os.path.join(tmp, "run_plain")
        out2 = os.path.join(tmp, "figs_plain")
        fabricate(run2, with_rel=False, with_interaction=False)
        rc, out, err = run(run2, "--out", out2, "--every", "30")
        check(rc == 0, "plain run exits 0 (rc=%d, stderr=%r)" % (rc, err.strip()))
        check_pngs(out2, all_figs[:6], out)
        check(not os.path.exists(os.path.join(out2, "interaction.png")),
              "interaction.png skipped without interaction columns")

        # 3. missing required column
        run3 = os.path.join(tmp, "run_missing_col")
        fabricate(run3, drop="t_s")
        rc, out, err = run(run3)
        csv3 = os.path.join(run3, "timeseries.csv")
        check(rc != 0, "missing t_s column gives non-zero exit (rc=%d)" % rc)
        check(("tools/plot: error: %s: missing required column 't_s'" % csv3) in err,
              "missing column error text (stderr=%r)" % err.strip())
        check(len(err.strip().splitlines()) == 1, "error message is one line")
        check(not any(f.endswith(".png") for f in os.listdir(run3)), "no PNGs on error")

        # 3b. a cell that is not a number, and a short row: the first bad one is named
        run3b = os.path.join(tmp, "run_bad_cell")
        fabricate(run3b)
        csv3b = os.path.join(run3b, "timeseries.csv")
        with open(csv3b) as fh:
            lines = fh.read().splitlines()
        cells = lines[5].split(",")
        cells[2] = "x1"
        lines[5] = ",".join(cells)
        lines[7] = ",".join(lines[7].split(",")[:-1])
        with open(csv3b, "w") as fh:
            fh.write("\n".join(lines) + "\n")
        rc, out, err = run(run3b)
        check(rc != 0 and ("tools/plot: error: %s: line 6, column 'A.x_L': not a number: 'x1'" % csv3b)
              in err, "bad cell named (rc=%d, stderr=%r)" % (rc, err.strip()))
        cells[2] = "0"
        lines[5] = ",".join(cells)
        with open(csv3b, "w") as fh:
            fh.write("\n".join(lines) + "\n")
        rc, out, err = run(run3b)
        check(rc != 0 and ("tools/plot: error: %s: line 8: 21 fields, header has 22" % csv3b) in err,
              "short row named (rc=%d, stderr=%r)" % (rc, err.strip()))

        # 4. missing summary.json
        run4 = os.path.join(tmp, "run_no_summary")
        fabricate(run4, summary_ok=False)
        rc, out, err = run(run4)
        check(rc != 0 and ("tools/plot: error: %s: " % os.path.join(run4, "summary.json")) in err,
              "missing summary.json gives error (rc=%d, stderr=%r)" % (rc, err.strip()))

        # 5. missing timeseries.csv
        run5 = os.path.join(tmp, "run_empty")
        os.makedirs(run5)
        rc, out, err = run(run5)
        check(rc != 0 and ("tools/plot: error: %s: " % os.path.join(run5, "timeseries.csv"))
              in err, "missing timeseries.csv gives error (rc=%d, stderr=%r)" % (rc, err.strip()))

        keep = os.environ.get("HELMSMAN_PLOT_KEEP")
        if keep:
            import shutil
            shutil.rmtree(keep, ignore_errors=True)
            shutil.copytree(tmp, keep)
            print("copied test runs to %s" % keep)

    print("%d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
