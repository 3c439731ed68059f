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
import difflib
import json
import numbers
import os

import numpy as np

from ._helmsman import ConfigError, Error, InternalError, NumericalError, PluginError
from . import _helmsman

__all__ = ["load", "Scenario", "Result", "manoeuvre", "manoeuvre_types", "plugins",
           "loaded_plugin_dirs", "Error", "ConfigError", "PluginError", "NumericalError",
           "InternalError"]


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


def plugins(plugin_dirs=()):
    """Every type the loaded plugins register: list of dicts with "interface" (Hull,
    Actuator, ForceModel, InteractionModel, Sensor, GuidanceLaw, Event, Monitor, Optimizer),
    "type" (the `type:` of the YAML), "library" (path, or "built-in") and "summary"."""
    return [dict(e) for e in _helmsman.plugins(_dirs(plugin_dirs))]


def loaded_plugin_dirs():
    """The plugin directories loaded so far in this process, in order."""
    return list(_helmsman.loaded_plugin_dirs())
