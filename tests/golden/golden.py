#!/usr/bin/env python3
"""Golden regression: what Helmsman computes today, frozen (issue: open core, item 1).

For every scenario under configs/ (the thesis programs #1-#10, the manoeuvres, formation
steaming), `helmsman run` is executed and its timeseries.csv is reduced to a decimated
trajectory (about 25 rows evenly spaced, always the first and the last row, every column:
the final states are the last row). `helmsman manoeuvre --type all` is run for every hull,
and its metrics are kept; `helmsman reproduce` gives the 49 measured values.

  golden.py --helmsman build/bin/helmsman            compare with tests/golden/data/
  golden.py --helmsman build/bin/helmsman --update   rewrite tests/golden/data/ (a deliberate
                                                     change: say why in the commit message)

Tolerance: 1e-9 relative, with an absolute floor of 1e-12 in the value's own unit. The CSV
and summary.json hold 10 significant digits, so an unchanged arithmetic reproduces every
printed digit; 1e-9 relative admits only a change in the last printed digit from a
rounding difference of the order of 1e-16 in a sum's order (a refactor that reorders a
sum). The absolute floor covers quantities that are zero to round-off (a sway speed of
1e-17 printed in full).

Only the Python standard library is used.
"""
import argparse
import concurrent.futures
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(HERE, "data")
REL_TOL = 1e-9
ABS_TOL = 1e-12
ROWS = 25


def scenarios():
    files = []
    for d in ("uhrin1976", "manoeuvres", "formation"):
        files += sorted(glob.glob(os.path.join(TOP, "configs", d, "*.yaml")))
    return files


def hulls():
    return sorted(glob.glob(os.path.join(TOP, "hulls", "*", "*.yaml")))


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=TOP)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr))
    return p


def decimate(rows):
    n = len(rows)
    if n <= ROWS:
        return rows
    keep = sorted(set([round(i * (n - 1) / (ROWS - 1)) for i in range(ROWS)]))
    return [rows[i] for i in keep]


def flatten(prefix, obj, out):
    """Numbers of a JSON document by key path (strings are kept as text)."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            flatten(prefix + "." + k if prefix else k, v, out)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            flatten("%s[%d]" % (prefix, i), v, out)
    elif isinstance(obj, bool) or obj is None:
        out[prefix] = str(obj)
    elif isinstance(obj, (int, float)):
        out[prefix] = repr(float(obj))
    else:
        out[prefix] = str(obj)


def case_run(helmsman, path, tmp):
    name = os.path.splitext(os.path.basename(path))[0]
    group = os.path.basename(os.path.dirname(path))
    out = os.path.join(tmp, group + "_" + name)
    run([helmsman, "run", path, "--out", out])
    with open(os.path.join(out, "timeseries.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    result = {"kind": "run", "columns": header, "rows": decimate(body), "nrows": len(body)}
    with open(os.path.join(out, "summary.json")) as f:
        summ = json.load(f)
    events = summ.get("events", [])
    result["events"] = events
    return "run/%s/%s" % (group, name), result


def case_manoeuvre(helmsman, hull, tmp):
    name = os.path.splitext(os.path.basename(hull))[0]
    out = os.path.join(tmp, "manoeuvre_" + name)
    run([helmsman, "manoeuvre", hull, "--type", "all", "--out", out, "--no-plots"])
    metrics = {}
    for s in sorted(glob.glob(os.path.join(out, "*", "summary.json"))):
        with open(s) as f:
            doc = json.load(f)
        flat = {}
        flatten("", doc.get("metrics", doc), flat)
        for k, v in flat.items():
            if "wall" in k:
                continue
            metrics[os.path.basename(os.path.dirname(s)) + "." + k] = v
    return "manoeuvre/" + name, {"kind": "values", "values": metrics}


def case_reproduce(helmsman, tmp):
    out = os.path.join(tmp, "reproduce")
    run([helmsman, "reproduce", "--out", out])
    values = {}
    with open(os.path.join(out, "reproduction.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if "CPU" in row["quantity"]:  # V37/V38 are timings of this machine, not results
                continue
            values[row["id"] + "." + row["quantity"]] = row["measured_value"]
            values[row["id"] + ".status"] = row["status"]
    return "reproduce", {"kind": "values", "values": values}


def close(a, b):
    try:
        x, y = float(a), float(b)
    except ValueError:
        return a == b
    if math.isnan(x) or math.isnan(y):
        return math.isnan(x) and math.isnan(y)
    if math.isinf(x) or math.isinf(y):
        return x == y
    return abs(x - y) <= max(ABS_TOL, REL_TOL * max(abs(x), abs(y)))


def compare(key, gold, new):
    errs = []
    if gold["kind"] == "run":
        if gold["nrows"] != new["nrows"]:
            errs.append("%s: %d recorded rows, golden %d" % (key, new["nrows"], gold["nrows"]))
            return errs
        idx = {c: i for i, c in enumerate(new["columns"])}
        for j, c in enumerate(gold["columns"]):
            # A command column that was NaN throughout (a command no component of the vessel
            # reads, e.g. cmd.speed of a ship without a speed plant) is not recorded since
            # the commands became declared channels; any other column must stay.
            all_nan = all(r[j].lower() == "nan" for r in gold["rows"])
            if c not in idx and not (all_nan and ".cmd." in c):
                errs.append("%s: column '%s' is gone" % (key, c))
        for r, (grow, nrow) in enumerate(zip(gold["rows"], new["rows"])):
            for j, c in enumerate(gold["columns"]):
                if c in idx and not close(grow[j], nrow[idx[c]]):
                    errs.append("%s: row %d (t_s %s) column %s: %s, golden %s" %
                                (key, r, grow[0], c, nrow[idx[c]], grow[j]))
        ge = [(e.get("T"), e.get("what")) for e in gold["events"]]
        ne = [(e.get("T"), e.get("what")) for e in new["events"]]
        if len(ge) != len(ne) or any(not close(a[0], b[0]) or a[1] != b[1] for a, b in zip(ge, ne)):
            errs.append("%s: events %s, golden %s" % (key, ne, ge))
    else:
        for k, v in gold["values"].items():
            if k not in new["values"]:
                errs.append("%s: value '%s' is gone" % (key, k))
            elif not close(v, new["values"][k]):
                errs.append("%s: %s = %s, golden %s" % (key, k, new["values"][k], v))
    return errs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--helmsman", required=True)
    ap.add_argument("--update", action="store_true")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--only", default="", help="substring of the case keys to run")
    a = ap.parse_args()
    helmsman = os.path.abspath(a.helmsman)
    tmp = tempfile.mkdtemp(prefix="helmsman_golden_")
    try:
        gold_file = os.path.join(DATA, "golden.json")
        gold = {}
        if not a.update:
            with open(gold_file) as f:
                gold = json.load(f)
        # (key, job): in a check, only the cases the golden file holds run (a hull or a
        # scenario added later is not golden until --update takes it in).
        jobs = [("run/%s/%s" % (os.path.basename(os.path.dirname(p)), os.path.splitext(os.path.basename(p))[0]),
                 case_run, (helmsman, p, tmp)) for p in scenarios()]
        jobs += [("manoeuvre/" + os.path.splitext(os.path.basename(h))[0], case_manoeuvre, (helmsman, h, tmp))
                 for h in hulls()]
        jobs.append(("reproduce", case_reproduce, (helmsman, tmp)))
        if not a.update:
            jobs = [j for j in jobs if j[0] in gold and (not a.only or a.only in j[0])]
        jobs = [(fn, args) for _, fn, args in jobs]
        results, failures = {}, []
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
            futs = {ex.submit(fn, *args): args for fn, args in jobs}
            for fut in concurrent.futures.as_completed(futs):
                try:
                    k, r = fut.result()
                    results[k] = r
                except Exception as e:  # a case that no longer runs is a regression too
                    failures.append(str(e))
        if failures:
            print("\n".join(failures))
            print("0 passed, %d failed" % len(failures))
            return 1
        if a.update:
            os.makedirs(DATA, exist_ok=True)
            with open(gold_file + ".tmp", "w") as f:
                json.dump(results, f, indent=0, sort_keys=True)
            os.replace(gold_file + ".tmp", gold_file)
            print("golden.py: wrote %d cases to %s" % (len(results), os.path.relpath(gold_file, TOP)))
            return 0
        passed, failed = 0, 0
        for k in sorted(gold):
            if a.only and a.only not in k:
                continue
            if k not in results:
                print("%s: case no longer produced" % k)
                failed += 1
                continue
            errs = compare(k, gold[k], results[k])
            if errs:
                failed += 1
                print("\n".join(errs[:20]) + ("\n... %d more" % (len(errs) - 20) if len(errs) > 20 else ""))
            else:
                passed += 1
        print("golden: %d passed, %d failed" % (passed, failed))
        return 1 if failed else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
