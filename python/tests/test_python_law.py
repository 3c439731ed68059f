"""Tests of guidance laws written in Python (`type: python`, plugins/guidance_python), from the
CLI (which embeds the interpreter) and from the helmsman package (which lends its own).

The reference: examples/python/heading_law.py is the C++ heading_pid law, operation for
operation, so examples/python/mariner_nonlinear_heading_20_python.yaml must give the run of
mariner_nonlinear_heading_20.yaml (the C++ law), to 1e-12.
"""
import csv
import json
import os
import pathlib
import re
import subprocess
import textwrap
import threading

import numpy as np
import pytest

import helmsman

SOURCE = pathlib.Path(os.environ.get("HELMSMAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples" / "python"
CPP = EXAMPLES / "mariner_nonlinear_heading_20.yaml"
PY = EXAMPLES / "mariner_nonlinear_heading_20_python.yaml"
HULL = SOURCE / "hulls" / "mariner_nonlinear" / "mariner_nonlinear.yaml"
LAW_FILE = EXAMPLES / "heading_law.py"

# The two laws do the same floating-point operations in the same order, so the runs agree to
# the last bit in practice; 1e-12 (absolute, on values of order 1 to 1e3: headings in deg,
# positions in L) leaves room only for a last-bit difference in a library function.
TOL = 1e-12


def cli():
    exe = os.environ.get("HELMSMAN_CLI")
    if not exe:
        exe = pathlib.Path(helmsman.__file__).resolve().parents[2] / "bin" / "helmsman"
    return str(exe)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return rows[0], {n: data[:, i] for i, n in enumerate(rows[0])}


def run_cli(out, scenario, *sets):
    args = [cli(), "-q", "run", str(scenario), "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True)
    names, cols = read_csv(out / "timeseries.csv")
    return names, cols, json.loads((out / "summary.json").read_text())


def assert_same_run(a, b, names):
    for n in names:
        np.testing.assert_allclose(a[n], b[n], rtol=0, atol=TOL, err_msg=n)


def test_python_law_equals_cpp_from_python():
    cpp = helmsman.load(CPP).run()
    py = helmsman.load(PY).run()
    # id: heading_pid gives the Python law the C++ law's columns
    assert py.columns == cpp.columns
    assert "heading_pid.error_deg" in py.columns
    assert_same_run(py, cpp, cpp.columns)
    for k, v in cpp.final_state.items():
        assert py.final_state[k] == pytest.approx(v, rel=0, abs=TOL), k
    # Real numbers: the autopilot turns the ship to the 20 deg reference, with the rudder to
    # starboard (negative) first; it settles within 2 deg of it by the end (250 s).
    assert py["ship.psi_deg"][-1] == pytest.approx(20.0, abs=2.0)
    assert py["ship.cmd.rudder_deg"].min() < -5
    assert py["heading_pid.psi_ref_deg"][-1] == 20.0


def test_python_law_equals_cpp_from_cli(tmp_path):
    names_c, cpp, sum_c = run_cli(tmp_path / "cpp", CPP)
    names_p, py, sum_p = run_cli(tmp_path / "py", PY)
    assert names_p == names_c
    assert_same_run(py, cpp, names_c)
    # summary.json's final state (12 significant digits)
    assert sum_p["final_state"] == sum_c["final_state"]
    # ... and the CLI's run of the Python law is the package's run of it (the CSV has 10
    # significant digits).
    res = helmsman.load(PY).run()
    for n in names_p:
        np.testing.assert_allclose(res[n], py[n], rtol=1e-9, atol=1e-12, err_msg=n)


def test_python_law_overrides_and_reruns():
    # params are free keys: --set reaches them; a run does not change the loaded scenario
    sc = helmsman.load(PY, set={"guidance[0].params.Kp": 2.0, "time.t_end_s": 60})
    ref = helmsman.load(CPP, set={"guidance[0].Kp": 2.0, "time.t_end_s": 60}).run()
    first, second = sc.run(), sc.run()
    assert_same_run(first, ref, ref.columns)
    for n in ref.columns:
        np.testing.assert_array_equal(first[n], second[n], err_msg=n)


def test_python_law_threads():
    """Two Python threads run scenarios with Python laws in parallel: the results equal the
    serial ones, and neither deadlocks (the runs release the GIL, the law takes it)."""
    sets = [{"guidance[0].params.Kp": 1.0}, {"guidance[0].params.Kp": 3.0}]
    scenarios = [helmsman.load(PY, set=s) for s in sets]
    serial = [sc.run() for sc in scenarios]
    for jobs in ([scenarios[0], scenarios[0]], scenarios):
        results = [None, None]
        errors = []

        def work(i, sc):
            try:
                results[i] = sc.run()
            except Exception as e:  # reported below
                errors.append(e)

        threads = [threading.Thread(target=work, args=(i, sc), daemon=True) for i, sc in enumerate(jobs)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=120)
            assert not t.is_alive(), "a run with a Python law did not finish (deadlock?)"
        assert not errors, errors
        for i, sc in enumerate(jobs):
            ref = serial[scenarios.index(sc)]
            for n in ref.columns:
                np.testing.assert_array_equal(results[i][n], ref[n], err_msg=n)
    # the two gains give different runs
    assert serial[0]["ship.psi_deg"][100] != serial[1]["ship.psi_deg"][100]


# --- errors ----------------------------------------------------------------------------------

SCENARIO = """\
scenario: law_errors
time: {{integrator: rk4, dt_T: 0.02, t_end_s: 40}}
vessels:
  - name: ship
    hull: {hull}
    initial: {{u: 1.0}}
    actuators: [{{type: rudder_servo}}]
guidance:
  - type: python
    vessel: ship
    period_T: 0.04
    module: {module}
    class: {cls}
    commands: [rudder_deg]
    params: {{gain: 2.0}}
"""

LAWS = '''\
class Good:
    def __init__(self, params, info):
        self.gain = params["gain"]

    def update(self, ctx):
        return {"rudder_deg": -self.gain * ctx.own.r}


class Raises:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        if ctx.T > 0.5:
            raise ValueError("the law fails at T = %g" % ctx.T)
        return None


class Divides:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        return {"rudder_deg": 1.0 / (ctx.T - ctx.T)}


class ReturnsText:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        return "rudder 5"


class UnknownCommand:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        return {"speed": 1.0}


class NotANumber:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        return {"rudder_deg": "five"}


class Infinite:
    def __init__(self, params, info):
        pass

    def update(self, ctx):
        return {"rudder_deg": float("inf")}


class BadInit:
    def __init__(self, params, info):
        self.k = params["no_such_param"]

    def update(self, ctx):
        return None


class NoUpdate:
    def __init__(self, params, info):
        pass
'''


def laws_module(tmp_path):
    """A module name of this test's own: a module is imported once per process."""
    return "laws_" + re.sub(r"\W", "_", tmp_path.name)


def write_case(tmp_path, module="laws", cls="Good"):
    """The scenario above in tmp_path, with the law `cls` of module `module` ('laws': LAWS,
    under a name of this test's own)."""
    laws = laws_module(tmp_path)
    (tmp_path / f"{laws}.py").write_text(LAWS)
    (tmp_path / "broken.py").write_text("import no_such_module_anywhere\n")
    f = tmp_path / f"{module}_{cls}.yaml"
    f.write_text(SCENARIO.format(hull=HULL, module=laws if module == "laws" else module, cls=cls))
    return f


def line_of(path, key):
    for i, line in enumerate(path.read_text().splitlines(), 1):
        if re.match(rf"\s*{key}:", line):
            return i
    raise AssertionError(key)


def cli_error(scenario):
    r = subprocess.run([cli(), "-q", "run", str(scenario), "--out", str(scenario.with_suffix(""))],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert not scenario.with_suffix("").exists(), "a failed run left its output directory"
    return r.stderr


def test_good_law_runs_from_a_temporary_directory(tmp_path):
    f = write_case(tmp_path)
    res = helmsman.load(f).run()
    # rudder_deg = -gain r, sampled every 2 steps (period_T 0.04, dt_T 0.02) from the yaw
    # rate of the sample's row, held for the next row (gain 2 from params)
    cmd, r = res["ship.cmd.rudder_deg"], res["ship.r"]
    np.testing.assert_array_equal(cmd[::2], -2.0 * r[::2])
    np.testing.assert_array_equal(cmd[1::2], cmd[:-1:2])
    assert np.abs(cmd).max() > 1e-4  # the trim of the nonlinear Mariner makes it yaw


@pytest.mark.parametrize("module,cls,key,pattern", [
    ("no_such_law_module", "Good", "module", r"cannot import Python module 'no_such_law_module'.*ModuleNotFoundError"),
    ("broken", "Good", "module", r"cannot import Python module 'broken'.*No module named 'no_such_module_anywhere'"),
    ("laws", "Missing", "class", r"has no class 'Missing'; classes in it: .*Good"),
    ("laws", "NoUpdate", "class", r"is not a class with a method update"),
    ("laws", "BadInit", "class", r"constructing python law LAWS.BadInit\(params, info\) raised KeyError: 'no_such_param'"),
])
def test_load_errors(tmp_path, module, cls, key, pattern):
    f = write_case(tmp_path, module, cls)
    where = rf"{re.escape(str(f))}:{line_of(f, key)}:\d+: error: guidance\[0\]\.{key}: "
    pattern = pattern.replace("LAWS", laws_module(tmp_path))
    with pytest.raises(helmsman.ConfigError) as e:
        helmsman.load(f)
    msg = str(e.value)
    assert re.search(where + ".*?" + pattern, msg, re.S), msg
    assert "Traceback (most recent call last)" in msg or cls in ("Missing", "NoUpdate"), msg
    stderr = cli_error(f)
    assert re.search(where + ".*?" + pattern, stderr, re.S), stderr


@pytest.mark.parametrize("cls,error,pattern,law_line", [
    ("Raises", helmsman.ConfigError, r"update\(ctx\) raised ValueError: the law fails at T = 0\.52", "raise ValueError"),
    ("Divides", helmsman.NumericalError, r"update\(ctx\) raised ZeroDivisionError: float division by zero", "1.0 / (ctx.T - ctx.T)"),
    ("ReturnsText", helmsman.ConfigError, r"update\(ctx\) returned a str at T = 0; return a dict", None),
    ("UnknownCommand", helmsman.ConfigError, r"update\(ctx\) returned command 'speed' at T = 0, which is not in its `commands:`; commands it may write: rudder_deg", None),
    ("NotANumber", helmsman.ConfigError, r"update\(ctx\) returned rudder_deg = 'five' at T = 0; give a number", None),
    ("Infinite", helmsman.NumericalError, r"update\(ctx\) returned rudder_deg = inf at T = 0; a command must be finite", None),
])
def test_run_errors(tmp_path, cls, error, pattern, law_line):
    f = write_case(tmp_path, "laws", cls)
    laws = laws_module(tmp_path)
    where = rf"{re.escape(str(f))}:{line_of(f, 'class')}:\d+: error: guidance\[0\]\.class: python law {laws}\.{cls}\."
    sc = helmsman.load(f)
    with pytest.raises(error) as e:
        sc.run()
    msg = str(e.value)
    assert re.search(where + pattern, msg, re.S), msg
    if law_line:  # the traceback names the law's file and line
        n = next(i for i, l in enumerate(LAWS.splitlines(), 1) if law_line in l)
        assert f'File "{tmp_path / (laws + ".py")}", line {n}, in update' in msg, msg
    stderr = cli_error(f)
    assert re.search(where + pattern, stderr, re.S), stderr


def test_bad_keys(tmp_path):
    f = write_case(tmp_path)
    text = f.read_text()
    bad = tmp_path / "bad_keys.yaml"
    bad.write_text(text.replace("commands: [rudder_deg]", "commands: []"))
    with pytest.raises(helmsman.ConfigError, match=r"guidance\[0\]\.commands: is empty"):
        helmsman.load(bad)
    bad.write_text(text.replace("commands: [rudder_deg]", "commands: [rudder_deg]\n    modul: x"))
    with pytest.raises(helmsman.ConfigError, match=r"modul"):
        helmsman.load(bad)
    bad.write_text(text.replace("commands: [rudder_deg]", "commands: [rudder_deg]\n    path: no_such_dir"))
    with pytest.raises(helmsman.ConfigError, match=r"guidance\[0\]\.path: .*no_such_dir' is not a directory"):
        helmsman.load(bad)
    bad.write_text(text.replace("commands: [rudder_deg]", "commands: [speed]"))
    with pytest.raises(helmsman.ConfigError, match=r"writes command 'speed'.*which no component"):
        helmsman.load(bad)


def test_path_key_and_info(tmp_path):
    # path: relative to the scenario file; info and the context carry what the docs say
    law_dir = tmp_path / "lawdir"
    law_dir.mkdir()
    (law_dir / "probe_law.py").write_text(textwrap.dedent('''\
        seen = {}

        class Probe:
            columns = ("T", "psi_deg")

            def __init__(self, params, info):
                seen["info"] = dict(info)
                seen["params"] = params
                self.T = self.psi = 0.0

            def update(self, ctx):
                seen.setdefault("ctx", sorted(vars(ctx)))
                seen.setdefault("own", sorted(vars(ctx.own)))
                seen["commands"] = dict(ctx.commands)
                self.T, self.psi = ctx.T, ctx.own.psi * 57.29577951308232
                return {"rudder_deg": -5.0}

            def record(self):
                return [self.T, self.psi]
        '''))
    f = tmp_path / "probe.yaml"
    f.write_text(SCENARIO.format(hull=HULL, module="probe_law", cls="Probe")
                 .replace("params: {gain: 2.0}", "path: lawdir\n    params: {a: [1, 2.5, x, true, null, '3']}"))
    res = helmsman.load(f).run()
    import probe_law  # the module helmsman imported (its directory is on sys.path now)
    seen = probe_law.seen
    assert seen["params"] == {"a": [1, 2.5, "x", True, None, "3"]}
    info = seen["info"]
    assert info["vessel"] == "ship" and info["commands"] == ["rudder_deg"]
    assert info["period_T"] == pytest.approx(0.04) and info["dt_T"] == pytest.approx(0.02)
    assert info["period_s"] == pytest.approx(0.04 * info["time_scale_s"])
    assert seen["ctx"] == ["T", "commands", "measurements", "own", "t_s", "vessel", "vessels"]
    assert seen["own"] == ["name", "psi", "r", "u", "v", "x", "y"]
    assert seen["commands"] == {"rudder_deg": -5.0}  # the held value the law set before
    assert "python.T" in res.columns and "python.psi_deg" in res.columns
    # the law turns the ship to port (positive rudder turns to port; -5 deg turns to starboard)
    assert res["ship.psi_deg"][-1] > 5
    np.testing.assert_allclose(res["python.psi_deg"][1:], res["ship.psi_deg"][:-1], atol=2.0)


def test_cli_loads_python_only_for_python_laws(tmp_path):
    """The plugin registers `python` without loading libpython; the first Python law loads the
    library that embeds it (plugins/guidance_python/README.md, "Two libraries")."""
    env = dict(os.environ, LD_DEBUG="files")  # the dynamic loader lists every library it maps
    r = subprocess.run([cli(), "-q", "run", str(CPP), "--out", str(tmp_path / "cpp")],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "libhelmsman_plugin_guidance_python.so" in r.stderr
    assert "libpython3" not in r.stderr and "libhelmsman_guidance_python_impl.so" not in r.stderr
    r = subprocess.run([cli(), "-q", "run", str(PY), "--out", str(tmp_path / "py")],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "libhelmsman_guidance_python_impl.so" in r.stderr and "libpython3" in r.stderr
