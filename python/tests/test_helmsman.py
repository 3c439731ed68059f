"""Tests of the Python package helmsman (python/README.md), run by ctest (test python_package):

    PYTHONPATH=<build>/python /usr/bin/python3 -m pytest python/tests

The CLI they compare with is $HELMSMAN_CLI (ctest sets it), else <build>/bin/helmsman next to
the package's <build>/python.
"""
import csv
import json
import os
import pathlib
import re
import subprocess
import threading
import time

import numpy as np
import pytest

import helmsman

SOURCE = pathlib.Path(os.environ.get("HELMSMAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TURN = SOURCE / "configs" / "uhrin1976" / "reference_turn.yaml"
MARINER = SOURCE / "hulls" / "mariner" / "mariner.yaml"


def cli():
    exe = os.environ.get("HELMSMAN_CLI")
    if not exe:  # <build>/python/helmsman/__init__.py -> <build>/bin/helmsman
        exe = pathlib.Path(helmsman.__file__).resolve().parents[2] / "bin" / "helmsman"
    return str(exe)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return names, {n: data[:, i] for i, n in enumerate(names)}


def run_cli(tmp_path, scenario, *sets):
    out = tmp_path / "cli"
    args = [cli(), "-q", "run", str(scenario), "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True)
    names, cols = read_csv(out / "timeseries.csv")
    summary = json.loads((out / "summary.json").read_text())
    return names, cols, summary


def test_run_equals_cli_csv(tmp_path):
    names, cols, summary = run_cli(tmp_path, TURN)
    res = helmsman.load(TURN).run()
    assert res.columns == names
    assert len(res) == len(cols["T"]) > 100
    for n in names:
        a = res[n]
        assert a.dtype == np.float64
        # The CSV holds 10 significant digits.
        np.testing.assert_allclose(a, cols[n], rtol=1e-9, atol=1e-12, err_msg=n)
        assert a[-1] == pytest.approx(cols[n][-1], rel=1e-9, abs=1e-12), n
    # summary.json holds the final state with 12 significant digits.
    assert set(res.final_state) == set(summary["final_state"])
    for k, v in summary["final_state"].items():
        assert res.final_state[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k
    # Real numbers: the 5 deg rudder pulse turns the reference ship about 12 deg to port.
    assert res.T_end == pytest.approx(45.0)
    assert -14 < res["A.psi_deg"][-1] < -10
    assert res["A.x_L"][-1] > 40


def test_scenario_properties():
    sc = helmsman.load(str(TURN))
    assert sc.name == "reference_turn"
    assert [v["name"] for v in sc.vessels] == ["A"]
    assert sc.vessels[0]["actuators"] == ["rudder_servo"]
    assert "A.x_L" in sc.state_names and "A.rudder_servo.delta_deg" in sc.state_names
    assert sc.columns[:2] == ["t_s", "T"]
    assert sc.dt_T == pytest.approx(0.04) and sc.t_end_T == pytest.approx(45.0)


def test_set_overrides(tmp_path):
    sets = {"time.t_end_T": 10, "vessels[0].initial.psi_deg": 5.5, "time.record_every": 1}
    res = helmsman.load(TURN, set=sets).run()
    assert res["T"][-1] == pytest.approx(10.0)
    assert res["A.psi_deg"][0] == pytest.approx(5.5)
    assert len(res) == 251  # 10 / 0.04 steps and the initial row
    # The same as the CLI's --set.
    names, cols, _ = run_cli(tmp_path, TURN, "time.t_end_T=10", "vessels[0].initial.psi_deg=5.5",
                             "time.record_every=1")
    for n in names:
        np.testing.assert_allclose(res[n], cols[n], rtol=1e-9, atol=1e-12, err_msg=n)
    # A list of "key=value" strings works too.
    res2 = helmsman.load(TURN, set=["time.t_end_T=10"]).run()
    assert res2.T_end == pytest.approx(10.0)


def test_result_containers():
    res = helmsman.load(TURN, set={"time.t_end_T": 2}).run()
    d = res.to_dict()
    assert list(d) == res.columns
    np.testing.assert_array_equal(d["A.u"], res["A.u"])
    with pytest.raises(KeyError, match="A.psi_deg"):
        res["A.psi_dg"]
    with pytest.raises(ValueError):
        res["A.u"][0] = 1.0  # read-only views
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            res.to_pandas()
    else:
        df = res.to_pandas()
        assert list(df.columns) == res.columns
        np.testing.assert_array_equal(df["A.x_L"].to_numpy(), res["A.x_L"])


def test_bad_file_raises_config_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(TURN.read_text().replace("t_end_T: 45.0", "t_end_TT: 45.0")
                   .replace("../../hulls", str(SOURCE / "hulls")))
    with pytest.raises(helmsman.ConfigError) as e:
        helmsman.load(bad)
    msg = str(e.value)
    assert re.search(re.escape(str(bad)) + r":\d+:\d+: error: ", msg), msg
    assert "t_end_TT" in msg
    assert isinstance(e.value, ValueError) and isinstance(e.value, helmsman.Error)
    # ... and the CLI prints the same message.
    r = subprocess.run([cli(), "check", str(bad)], capture_output=True, text=True)
    assert r.returncode == 1 and msg in r.stderr


def test_bad_override_and_missing_file(tmp_path):
    with pytest.raises(helmsman.ConfigError, match=r"--set"):
        helmsman.load(TURN, set={"time.no_such_key": 1})
    with pytest.raises(helmsman.ConfigError):
        helmsman.load(tmp_path / "missing.yaml")
    with pytest.raises(helmsman.ConfigError):
        helmsman.load(TURN, set={"time.t_end_T": object()})


def test_numerical_error():
    # x_L runs from 5 to 50 ship lengths: above a blow-up limit of 10 it is a NumericalError.
    sc = helmsman.load(TURN, set={"time.blowup_limit": 10})
    with pytest.raises(helmsman.NumericalError) as e:
        sc.run()
    assert isinstance(e.value, ArithmeticError) and isinstance(e.value, helmsman.Error)
    assert "A.x_L" in str(e.value), str(e.value)


def test_threads_equal_serial():
    sets = [{"time.t_end_T": 300}, {"time.t_end_T": 300, "events[0].value": -5.0}]
    scenarios = [helmsman.load(TURN, set=s) for s in sets]
    serial = [sc.run() for sc in scenarios]
    # The same loaded scenario in two threads, and two scenarios in two threads.
    for jobs in ([scenarios[0], scenarios[0]], scenarios):
        results = [None, None]

        def work(i, sc):
            results[i] = sc.run()

        threads = [threading.Thread(target=work, args=(i, sc)) for i, sc in enumerate(jobs)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=120)
            assert not t.is_alive(), "a run did not finish (deadlock?)"
        for i, sc in enumerate(jobs):
            ref = serial[scenarios.index(sc)]
            assert results[i].columns == ref.columns
            for n in ref.columns:
                np.testing.assert_array_equal(results[i][n], ref[n], err_msg=n)
            assert results[i].final_state == ref.final_state


def test_run_releases_gil():
    sc = helmsman.load(TURN, set={"time.t_end_T": 20000})
    t0 = time.perf_counter()
    sc.run()
    serial_s = time.perf_counter() - t0
    assert serial_s > 0.05, "the run is too short to see the GIL"
    worker = threading.Thread(target=sc.run)
    worker.start()
    # While the worker runs in C++, this thread keeps running Python: no long gap.
    last, gap = time.perf_counter(), 0.0
    while worker.is_alive():
        now = time.perf_counter()
        gap = max(gap, now - last)
        last = now
    worker.join()
    assert gap < 0.5 * serial_s, f"Python was blocked for {gap:.3f} s of a {serial_s:.3f} s run"


def test_manoeuvre_matches_cli(tmp_path):
    m = helmsman.manoeuvre(MARINER, type="turning_circle", side="starboard")
    out = tmp_path / "man"
    subprocess.run([cli(), "-q", "manoeuvre", str(MARINER), "--type", "turning_circle", "--side", "starboard",
                    "--no-plots", "--out", str(out)], check=True)
    summary = json.loads((out / "turning_circle" / "summary.json").read_text())
    ref = summary["metrics"]
    assert m["advance_L"] == pytest.approx(ref["advance_L"], rel=1e-9)
    assert m["tactical_diameter_L"] == pytest.approx(ref["tactical_diameter_L"], rel=1e-9)
    assert 2.0 < m["advance_L"] < 6.0  # ship lengths
    assert m["side"] == "starboard" and m["type"] == "turning_circle"
    assert m["imo"] == summary["imo"] and m["imo"]["advance"]["pass"]
    assert m["approach"]["rudder_trim_deg"] == pytest.approx(summary["approach"]["rudder_trim_deg"], rel=1e-9, abs=1e-12)
    track = m["track"]
    assert set(track) >= {"T", "t_s", "x_L", "y_L", "psi_deg", "u", "v", "r", "rudder_deg"}
    assert all(isinstance(a, np.ndarray) and len(a) == len(track["T"]) for a in track.values())
    np.testing.assert_allclose(track["t_s"], track["T"] * m["hull"]["time_scale_s"])
    assert track["psi_deg"][-1] > 180  # a starboard turn: the heading increases
    with pytest.raises(ValueError, match="known"):
        helmsman.manoeuvre(MARINER, type="circle")
    with pytest.raises(helmsman.ConfigError):
        helmsman.manoeuvre(tmp_path / "no_hull.yaml")


def test_plugins():
    entries = helmsman.plugins()
    assert all(set(e) == {"interface", "type", "library", "summary"} for e in entries)
    hulls = {e["type"]: e for e in entries if e["interface"] == "Hull"}
    assert "linear_3dof" in hulls
    assert hulls["linear_3dof"]["library"].endswith("libhelmsman_plugin_linear_3dof.so")
    assert any(e["interface"] == "GuidanceLaw" and e["type"] == "heading_pid" for e in entries)
    assert helmsman.loaded_plugin_dirs()
    with pytest.raises(helmsman.PluginError, match="does not exist"):
        helmsman.plugins(plugin_dirs=["/nonexistent/helmsman/plugins"])


def test_docstrings_state_units():
    for text in (helmsman.__doc__, helmsman.Result.__doc__, helmsman.manoeuvre.__doc__):
        assert "ship lengths" in text and "units of u1" in text and "rad per unit T" in text
