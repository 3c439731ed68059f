"""Tests of helmsman.optimize and helmsman.sweep against the CLI verbs (the same library code),
and with guidance laws written in Python on the optimiser's and the sweep's threads."""
import csv
import json
import os
import pathlib
import subprocess
import threading

import numpy as np
import pytest

import helmsman

SOURCE = pathlib.Path(os.environ.get("HELMSMAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA = pathlib.Path(__file__).resolve().parent / "data"


def cli():
    exe = os.environ.get("HELMSMAN_CLI")
    if not exe:
        exe = pathlib.Path(helmsman.__file__).resolve().parents[2] / "bin" / "helmsman"
    return str(exe)


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_optimize_equals_cli(tmp_path):
    res = helmsman.optimize(DATA / "opt_heading.yaml", threads=2)
    out = tmp_path / "opt"
    subprocess.run([cli(), "-q", "optimize", str(DATA / "opt_heading.yaml"), "--out", str(out), "--threads", "2"],
                   check=True)
    best = json.loads((out / "best.json").read_text())
    # best.json and history.csv hold 17 significant digits: the same doubles
    assert res.best == best["best"]
    assert res.cost == best["cost"]
    assert (res.evaluations, res.trials, res.code, res.termination, res.success) == (
        best["evaluations"], best["trials"], best["code"], best["termination"], best["success"])
    assert res.optimizer == best["optimizer"]
    names, hist = read_history(out / "history.csv")
    assert names == ["evaluation", "Kp", "Kd_s", "cost"]
    assert list(res.history) == names
    for j, n in enumerate(names):
        np.testing.assert_array_equal(res.history[n], hist[:, j], err_msg=n)
    # Real numbers: 30 evaluations improve on the start (Kp 1, Kd_s 10), within the bounds
    assert res.evaluations == 30 == len(res.history["cost"])
    assert res.cost < res.history["cost"][0]
    assert res.cost == res.history["cost"].min()
    assert 0.2 <= res.best["Kp"] <= 5.0 and 1.0 <= res.best["Kd_s"] <= 40.0
    assert [p["name"] for p in res.parameters] == ["Kp", "Kd_s"]
    np.testing.assert_array_equal(res.x, [res.best["Kp"], res.best["Kd_s"]])


def test_optimize_python_law_on_optimizer_threads():
    """The same optimisation with the autopilot written in Python: its candidates run on two
    C++ threads, each taking the GIL for the law; the same law gives the same evaluations."""
    cpp = helmsman.optimize(DATA / "opt_heading.yaml", threads=2)
    result = {}

    def work():
        result["py"] = helmsman.optimize(DATA / "opt_heading_python.yaml", threads=2)

    t = threading.Thread(target=work, daemon=True)
    t.start()
    t.join(timeout=300)
    assert not t.is_alive(), "the optimisation with a Python law did not finish (deadlock?)"
    py = result["py"]
    # 1e-12 relative: the two laws compute the same doubles (test_python_law.py), so the
    # costs, and the optimiser's path through them, are the same
    assert py.evaluations == cpp.evaluations
    np.testing.assert_allclose(py.history["cost"], cpp.history["cost"], rtol=1e-12)
    np.testing.assert_allclose(py.x, cpp.x, rtol=1e-12)


def test_optimize_errors(tmp_path):
    with pytest.raises(helmsman.ConfigError):
        helmsman.optimize(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text((DATA / "opt_heading.yaml").read_text()
                   .replace("../../../examples", str(SOURCE / "examples"))
                   .replace("heading_pid.error_deg", "heading_pid.no_such_column"))
    with pytest.raises(helmsman.ConfigError, match=rf"{bad}:\d+:\d+: error: .*no_such_column"):
        helmsman.optimize(bad)
    with pytest.raises(ValueError):
        helmsman.optimize(DATA / "opt_heading.yaml", threads=0)


def test_sweep_equals_cli(tmp_path):
    out = tmp_path / "py"
    res = helmsman.sweep(DATA / "sweep_heading.yaml", out=out, threads=2)
    ref = tmp_path / "cli"
    subprocess.run([cli(), "-q", "sweep", str(DATA / "sweep_heading.yaml"), "--out", str(ref), "--threads", "2"],
                   check=True)
    with open(ref / "results.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert res.columns == rows[0]
    assert len(res) == res.cases == res.finished == 6 and res.failed == 0
    for j, n in enumerate(rows[0]):
        if n == "wall_s":
            assert (res[n] > 0).all()
            continue
        col = [r[j] for r in rows[1:]]
        if n in ("status", "reason"):
            assert list(res[n]) == col, n
        else:  # 17 significant digits: the same doubles
            np.testing.assert_array_equal(res[n], [float(x) for x in col], err_msg=n)
    summary = json.loads((ref / "summary.json").read_text())
    assert res.summary == summary
    assert (out / "results.csv").is_file() and res.out == os.fspath(out)
    # Real numbers: the grid (the last key, Kd_s, varies fastest); at t = 150 s the gains
    # Kp >= 1 hold the heading within 2 deg of the 20 deg reference, while Kp = 0.5 is still
    # overshooting it by some 10 deg
    np.testing.assert_array_equal(res["guidance[0].Kp"], [0.5, 0.5, 1.0, 1.0, 2.0, 2.0])
    np.testing.assert_array_equal(res["guidance[0].Kd_s"], [5.0, 10.0] * 3)
    psi = res["final.ship.psi_deg"]
    assert (np.abs(psi[2:] - 20.0) < 2.0).all() and (psi[:2] > 25.0).all(), psi
    assert list(res["status"]) == ["ok"] * 6
    assert summary["metrics"]["cost.iae_heading"]["count"] == 6


def test_sweep_python_law_and_temporary_out():
    """The sweep with the Python autopilot: cases on the sweep's threads (not Python threads),
    the same metrics as the C++ law; out=None leaves no directory behind."""
    cpp = helmsman.sweep(DATA / "sweep_heading.yaml", threads=2)
    py = helmsman.sweep(DATA / "sweep_heading_python.yaml", threads=2)
    assert py.out is None
    metrics = [n for n in cpp.columns if n.startswith(("final.", "max_abs.", "cost."))]
    assert len(metrics) == 3
    for n in metrics:
        # 1e-12 relative: the same law, so the same doubles (test_python_law.py)
        np.testing.assert_allclose(py[n], cpp[n], rtol=1e-12, err_msg=n)
    with pytest.raises(KeyError, match="final.ship.psi_deg"):
        py["final.ship.psi_dg"]


def test_sweep_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((DATA / "sweep_heading.yaml").read_text()
                   .replace("../../../examples", str(SOURCE / "examples"))
                   .replace("final: [ship.psi_deg]", "final: [ship.no_such_column]"))
    with pytest.raises(helmsman.ConfigError, match=rf"{bad}:\d+:\d+: error: .*no_such_column"):
        helmsman.sweep(bad, out=tmp_path / "out")
    assert not (tmp_path / "out" / "results.csv").exists()
