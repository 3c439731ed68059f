"""Helmsman from Python: load and run scenarios, run standard manoeuvres, list plugins.

    import helmsman
    sc = helmsman.load("configs/uhrin1976/reference_turn.yaml", set={"time.t_end_T": 40})
    res = sc.run()
    res["A.psi_deg"]            # numpy float64 array, degrees
    res.to_pandas()             # a DataFrame, when pandas is installed

    m = helmsman.manoeuvre("hulls/mariner/mariner.yaml", type="turning_circle")
    m["advance_L"], m["tactical_diameter_L"]   # ship lengths

Units of the recorded columns (the CSV columns of `helmsman run`, README.md "CSV columns"):

    t_s                 time in seconds
    T                   nondimensional time, T = t u1 / L (u1 the approach speed, L the length
                        of the first vessel's hull)
    <v>.x_L, <v>.y_L    position north and east, in ship lengths L (of the first vessel)
    <v>.psi_deg         heading, degrees (clockwise from north, continuous, not wrapped)
    <v>.u, <v>.v        surge and sway speed, in units of u1
    <v>.r               yaw rate, rad per unit T
    <v>.speed_kt        speed, knots
    <v>.rudder_deg      rudder angle of the thesis hulls, degrees (positive turns to port)
    <v>.cmd.<command>   a command channel, in its own unit (rudder_deg: degrees)
    <v>.sig.<signal>    a signal channel, in its own unit
    <v>.<actuator>.<c>  an actuator's states and outputs (e.g. rudder_servo.delta_deg, degrees)
    <law>.<c>           a guidance law's outputs (e.g. heading_pid.error_deg, degrees)
    rel.<A>.<B>.ADX/ADY separation of B from A in A's heading axes, ship lengths

Plugins are loaded once per process, from the build tree's lib/helmsman/plugins (or, for an
installed package, <prefix>/lib/helmsman/plugins), then from the directories in the
environment variable HELMSMAN_PLUGIN_PATH (colon-separated), then from every `plugin_dirs=`
given to load(), manoeuvre() or plugins().

Errors: helmsman.ConfigError (a ValueError) for bad input, with the 'file:line:col: error:
...' message of the CLI; helmsman.PluginError (a ConfigError) for plugin libraries;
helmsman.NumericalError (an ArithmeticError) for NaN, Inf or blow-up during a run. All derive
from helmsman.Error.

Runs and manoeuvres release the GIL: Python threads can run scenarios in parallel.
"""
import csv
import difflib
import json
import numbers
import os
import tempfile

import numpy as np

from ._helmsman import ConfigError, Error, InternalError, NumericalError, PluginError
from . import _helmsman
from .output import read_output  # timeseries.h5 or .csv of `helmsman run` (output.py)

__all__ = ["load", "Scenario", "Result", "manoeuvre", "manoeuvre_types", "optimize",
           "OptimizeResult", "sweep", "SweepResult", "plugins", "loaded_plugin_dirs", "Error",
           "ConfigError", "PluginError", "NumericalError", "InternalError"]


def _yaml_value(value):
    """A Python value as the right-hand side of a --set override (YAML text)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # shortest text that reads back to the same double
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)  # JSON is YAML flow style
    raise ConfigError(f"set=: cannot write a value of type {type(value).__name__} ({value!r}); "
                      "give a number, bool, str, list or dict")


def _overrides(set):
    """set= as the CLI's 'key.path=value' strings: a mapping, or an iterable of such strings."""
    if set is None:
        return []
    if isinstance(set, dict):
        out = []
        for key, value in set.items():
            if not isinstance(key, str) or not key:
                raise ConfigError(f"set=: key {key!r} must be a non-empty str such as 'time.t_end_T'")
            out.append(f"{key}={_yaml_value(value)}")
        return out
    if isinstance(set, str):
        raise ConfigError("set=: give a dict such as {'time.t_end_T': 10} (or a list of 'key=value' strings)")
    return [str(s) for s in set]


def _dirs(plugin_dirs):
    if isinstance(plugin_dirs, (str, os.PathLike)):
        plugin_dirs = [plugin_dirs]
    return [os.fspath(d) for d in plugin_dirs]


def load(path, set=None, plugin_dirs=()):
    """Loads a scenario file (YAML, README.md "Scenario files") and returns a Scenario.

    path        -- the scenario file (str or path-like); relative hull paths in it are
                   relative to the file, as for the CLI.
    set         -- overrides, like the CLI's --set: {"time.t_end_T": 10,
                   "vessels[0].initial.psi_deg": 5}; values become YAML text (numbers,
                   bools, strings, lists and dicts). A list of "key=value" strings is
                   accepted too.
    plugin_dirs -- further plugin directories to load (once per process).

    Raises helmsman.ConfigError (message 'file:line:col: error: key.path: ...') on bad input.
    """
    raw = _helmsman.load(os.fspath(path), _overrides(set), _dirs(plugin_dirs))
    return Scenario(raw)


class Scenario:
    """A loaded scenario. It is immutable: every run() starts from the initial state with its
    own run data, so one Scenario can be run many times, also from several threads at once.

    name         -- the scenario's `scenario:` name
    description  -- its `description:`
    file         -- the scenario file
    vessels      -- list of dicts: name, hull (file), hull_model, length_ft, actuators (ids),
                    commands (channel names)
    state_names  -- the names of the integrated states ("A.x_L", "A.rudder_servo.delta_deg", ...)
    columns      -- the names of the recorded columns (see the module docstring for units)
    time_scale_s -- seconds per unit of T (L / u1 of the first vessel)
    dt_T, t_end_T -- the step and the end time, nondimensional T
    integrator   -- "rk4", "rk_gill", "trapz" or "euler"
    """

    def __init__(self, raw):
        self._raw = raw

    name = property(lambda self: self._raw.name)
    description = property(lambda self: self._raw.description)
    file = property(lambda self: self._raw.file)
    vessels = property(lambda self: self._raw.vessels)
    state_names = property(lambda self: list(self._raw.state_names))
    columns = property(lambda self: list(self._raw.columns))
    time_scale_s = property(lambda self: self._raw.time_scale_s)
    dt_T = property(lambda self: self._raw.dt_T)
    t_end_T = property(lambda self: self._raw.t_end_T)
    integrator = property(lambda self: self._raw.integrator)

    def run(self):
        """Runs the scenario from its initial state and returns a Result. The GIL is released
        during the run. Raises helmsman.NumericalError on NaN, Inf or blow-up."""
        return Result(self._raw.run(), self.time_scale_s)

    def __repr__(self):
        return f"<helmsman.Scenario {self.name!r} from {self.file!r}>"


class Result:
    """The recorded run of a Scenario: the columns of the CLI's timeseries.csv.

    columns      -- the column names, in the CSV's order
    result[name] -- one column as a read-only numpy float64 array (one value per recorded
                    row). Units: t_s seconds; T nondimensional (T = t u1 / L); <v>.x_L,
                    <v>.y_L ship lengths; <v>.psi_deg degrees; <v>.u, <v>.v units of u1;
                    <v>.r rad per unit T; <v>.speed_kt knots; *_deg degrees (the module
                    docstring lists them all)
    to_dict()    -- {name: array copy}
    to_pandas()  -- a pandas DataFrame of the columns (ImportError without pandas)
    events       -- list of (T, text): what the monitors recorded (T nondimensional)
    final_state  -- {state name: value} at the end of the run (units as the columns)
    steps, T_end, wall_s -- integration steps, end time (T), wall-clock time (s)
    """

    def __init__(self, raw, time_scale_s):
        self.columns = list(raw["columns"])
        self._data = raw["data"]  # shape (columns, rows); row i of it is column i
        self._data.flags.writeable = False
        self._index = {name: i for i, name in enumerate(self.columns)}
        self.events = [(float(T), str(what)) for T, what in raw["events"]]
        self.final_state = dict(raw["final_state"])
        self.steps = int(raw["steps"])
        self.T_end = float(raw["T_end"])
        self.wall_s = float(raw["wall_s"])
        self.time_scale_s = float(time_scale_s)

    def __getitem__(self, name):
        try:
            return self._data[self._index[name]]
        except KeyError:
            close = difflib.get_close_matches(str(name), self.columns, n=5)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise KeyError(f"no column {name!r}{hint} (Result.columns lists them)") from None

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        """The number of recorded rows."""
        return self._data.shape[1]

    def keys(self):
        return list(self.columns)

    def to_dict(self):
        """{column name: numpy float64 array} (copies), in the CSV's column order."""
        return {name: self._data[i].copy() for i, name in enumerate(self.columns)}

    def to_pandas(self):
        """The columns as a pandas DataFrame (one row per recorded step)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Result.to_pandas() needs pandas (Debian: apt-get install python3-pandas); "
                              "Result.to_dict() gives the same columns as numpy arrays") from e
        return pandas.DataFrame(self.to_dict(), columns=self.columns)

    def __repr__(self):
        return f"<helmsman.Result {len(self)} rows x {len(self.columns)} columns, T_end = {self.T_end:g}>"


def manoeuvre_types():
    """The standard manoeuvres: turning_circle, zigzag_10_10, zigzag_20_20, pull_out, spiral."""
    return list(_helmsman.manoeuvre_types())


def manoeuvre(hull, type="turning_circle", side="starboard", dt_T=0.02, plugin_dirs=()):
    """Runs one standard manoeuvre of a hull (as `helmsman manoeuvre HULL --type TYPE --side
    SIDE`; tools/manoeuvre/README.md) from the trimmed steady approach, and returns a dict:

    the metrics of the manoeuvre (the "metrics" of the CLI's summary.json), e.g. for
    turning_circle: advance_L, transfer_L, tactical_diameter_L, steady_diameter_L (ship
    lengths), time_to_90_s (seconds), time_to_90_T (T), steady_yaw_rate_deg_s, drift_angle_deg;
    for the zig-zags: first_overshoot_deg, second_overshoot_deg (degrees), period_s ...;
    and
    "imo"      -- the IMO MSC.137(76) checks: {id: {criterion, unit, limit, value, pass, result}}
    "track"    -- the ship's recorded run, numpy float64 arrays: T (nondimensional), t_s
                  (seconds), x_L, y_L (ship lengths), psi_deg (degrees), u, v (units of u1),
                  r (rad per unit T), rudder_deg, cmd_rudder_deg (degrees, relative to the
                  trim rudder of the approach; positive turns to port)
    "hull"     -- name, path, rudder_stops_deg, rudder_rate_deg_s, length_m, speed_m_s,
                  L_over_V_s, time_scale_s (seconds per unit T)
    "approach" -- the steady approach: rudder_trim_deg, speed_u1, command, command_value
    "type", "side", "wall_s"

    hull -- a hull YAML (hulls/<hull>/<hull>.yaml); type -- one of manoeuvre_types();
    side -- "starboard" or "port" (turning circle and zig-zags); dt_T -- the step, in T.
    """
    if type not in manoeuvre_types():
        raise ValueError(f"manoeuvre type {type!r} is not known; known: {', '.join(manoeuvre_types())}")
    if side not in ("starboard", "port"):
        raise ValueError(f"side {side!r}: give 'starboard' or 'port'")
    if not (0 < float(dt_T) <= 1):
        raise ValueError(f"dt_T = {dt_T!r} must be in (0, 1]")
    raw = _helmsman.manoeuvre(os.fspath(hull), type, side, float(dt_T), _dirs(plugin_dirs))
    out = json.loads(raw["metrics_json"])
    out["imo"] = json.loads(raw["imo_json"])
    out["track"] = dict(raw["track"])
    out["hull"] = dict(raw["hull"])
    out["approach"] = dict(raw["approach"])
    out["type"] = type
    out.setdefault("side", side)
    out["wall_s"] = raw["wall_s"]
    return out


def optimize(file, threads=None, plugin_dirs=()):
    """Runs the optimiser of an optimisation file (configs/optimize/README.md; as `helmsman
    optimize FILE --threads N`, the same library code) and returns an OptimizeResult. The
    candidates of a batch run in parallel threads on one loaded scenario; the GIL is released.
    Nothing is written (the CLI keeps history.csv, a checkpoint and restarts); Ctrl-C raises
    KeyboardInterrupt after the current batch.

    file    -- the optimisation YAML: a scenario, tunable parameters with bounds and start, a
               cost from recorded signals (IAE, ITAE, ISE, ITSE over a window), an optimiser
               (box_complex, nlopt:<ALGORITHM>)
    threads -- threads for the evaluations (default: the file's `threads:`, else one per core)
    """
    if threads is not None and (int(threads) != threads or threads < 1):
        raise ValueError(f"threads = {threads!r} must be a whole number >= 1 (or None)")
    raw = _helmsman.optimize(os.fspath(file), int(threads or 0), _dirs(plugin_dirs))
    return OptimizeResult(raw)


class OptimizeResult:
    """The result of optimize().

    name, file, scenario -- the optimisation's name, its file and its scenario file
    optimizer    -- the optimiser, as best.json's "optimizer" describes it
    parameters   -- list of dicts: name, lower, upper, start, tunable (the file's parameters,
                    in their units, e.g. a gain in rudder deg per deg)
    best         -- {parameter name: value} of the best point (best.json's "best")
    x            -- the best point as a numpy float64 array, in the order of parameters
    cost         -- its cost (the file's cost: e.g. IAE in signal units times T)
    evaluations, trials, code, termination, success -- as in best.json
    history      -- {"evaluation", <parameter names...>, "cost"}: numpy arrays, one value per
                    evaluation in the optimiser's order (history.csv of the CLI)
    wall_s       -- wall-clock time of the optimisation, seconds
    """

    def __init__(self, raw):
        self.name = raw["name"]
        self.file = raw["file"]
        self.scenario = raw["scenario"]
        self.optimizer = raw["optimizer"]
        self.parameters = [dict(p) for p in raw["parameters"]]
        names = [p["name"] for p in self.parameters]
        self.x = np.asarray(raw["x"], dtype=np.float64)
        self.best = {n: float(v) for n, v in zip(names, self.x)}
        self.cost = float(raw["cost"])
        self.evaluations = int(raw["evaluations"])
        self.trials = int(raw["trials"])
        self.code = int(raw["code"])
        self.termination = str(raw["termination"])
        self.success = bool(raw["success"])
        self.wall_s = float(raw["wall_s"])
        hx = np.asarray(raw["history_x"], dtype=np.float64).reshape(-1, len(names))
        self.history = {"evaluation": np.arange(1, len(hx) + 1, dtype=np.float64)}
        for j, n in enumerate(names):
            self.history[n] = hx[:, j].copy()
        self.history["cost"] = np.asarray(raw["history_cost"], dtype=np.float64)

    def __repr__(self):
        best = ", ".join(f"{k}={v:.6g}" for k, v in self.best.items())
        return f"<helmsman.OptimizeResult {self.name!r}: cost {self.cost:.6g} at {best}; {self.evaluations} evaluations>"


def sweep(file, out=None, threads=None, plugin_dirs=()):
    """Runs a sweep file (tools/sweep/README.md; as `helmsman sweep FILE --out DIR --threads
    N`, the same library code: the cases on a pool of threads, the GIL released) and returns a
    SweepResult with the results table and the statistics.

    out     -- the output directory: results.csv, summary.json and journal/ as the CLI writes
               them; a sweep stopped (Ctrl-C: KeyboardInterrupt after the running cases) and
               started again with the same out runs only the missing cases. None: a temporary
               directory, removed afterwards.
    threads -- threads (default one per core)
    """
    if threads is not None and (int(threads) != threads or not 1 <= threads <= 1024):
        raise ValueError(f"threads = {threads!r} must be a whole number in 1..1024 (or None)")
    file = os.fspath(file)
    if out is None:
        with tempfile.TemporaryDirectory(prefix="helmsman_sweep_") as tmp:
            raw = _helmsman.sweep(file, tmp, int(threads or 0), _dirs(plugin_dirs))
            return SweepResult(raw, tmp, keep_out=False)
    out = os.fspath(out)
    raw = _helmsman.sweep(file, out, int(threads or 0), _dirs(plugin_dirs))
    return SweepResult(raw, out, keep_out=True)


def _column(values):
    """A results.csv column as a float64 array, or a str array if some value is not a number."""
    try:
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


class SweepResult:
    """The result of sweep(): the table of results.csv and the statistics of summary.json.

    name, file   -- the sweep's name and file
    out          -- its output directory (None for a temporary one)
    columns      -- the results.csv column names, in order: case, the inputs (--set keys), the
                    seeds, the metrics (final.<column>, max_abs.<column>, cost.<name>,
                    events, collision_warnings), status, reason, wall_s
    result[name] -- one column, one value per case in case order: numpy float64 arrays (the
                    metrics in the units of their recorded columns, wall_s in seconds), str
                    arrays for status ("ok"/"failed"), reason, and for inputs that are words
    summary      -- summary.json as a dict: {"sweep", "file", "cases", "finished", "failures",
                    "seed", "metrics": {name: {count, mean, sd, min, max, q05, q25, median,
                    q75, q95}}}
    cases, finished, failed -- case counts
    to_dict(), to_pandas()  -- the table
    """

    def __init__(self, raw, out, keep_out):
        self.name = raw["name"]
        self.file = raw["file"]
        self.out = out if keep_out else None
        self.cases = int(raw["cases"])
        self.finished = int(raw["finished"])
        self.failed = int(raw["failed"])
        with open(os.path.join(out, "results.csv"), newline="") as f:
            rows = list(csv.reader(f))
        self.columns = rows[0]
        body = rows[1:]
        self._data = {}
        for j, n in enumerate(self.columns):
            values = [r[j] if j < len(r) else "" for r in body]
            self._data[n] = np.array(values, dtype=str) if n in ("status", "reason") else _column(values)
        for a in self._data.values():
            a.flags.writeable = False
        with open(os.path.join(out, "summary.json")) as f:
            self.summary = json.load(f)

    def __getitem__(self, name):
        try:
            return self._data[name]
        except KeyError:
            close = difflib.get_close_matches(str(name), self.columns, n=5)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise KeyError(f"no column {name!r}{hint} (SweepResult.columns lists them)") from None

    def __contains__(self, name):
        return name in self._data

    def __len__(self):
        """The number of cases in the table."""
        return len(self._data[self.columns[0]]) if self.columns else 0

    def keys(self):
        return list(self.columns)

    def to_dict(self):
        return {n: self._data[n].copy() for n in self.columns}

    def to_pandas(self):
        try:
            import pandas
        except ImportError as e:
            raise ImportError("SweepResult.to_pandas() needs pandas (Debian: apt-get install python3-pandas); "
                              "SweepResult.to_dict() gives the same columns as numpy arrays") from e
        return pandas.DataFrame(self.to_dict(), columns=self.columns)

    def __repr__(self):
        return f"<helmsman.SweepResult {self.name!r}: {self.finished}/{self.cases} cases, {self.failed} failed>"


def plugins(plugin_dirs=()):
    """Every type the loaded plugins register: list of dicts with "interface" (Hull,
    Actuator, ForceModel, InteractionModel, Sensor, GuidanceLaw, Event, Monitor, Optimizer),
    "type" (the `type:` of the YAML), "library" (path, or "built-in") and "summary"."""
    return [dict(e) for e in _helmsman.plugins(_dirs(plugin_dirs))]


def loaded_plugin_dirs():
    """The plugin directories loaded so far in this process, in order."""
    return list(_helmsman.loaded_plugin_dirs())
