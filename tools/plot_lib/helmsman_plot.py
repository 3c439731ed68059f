"""Thesis-style plotting of Helmsman run directories.

A run directory holds ``timeseries.csv`` (header row, then numeric rows) or
``timeseries.h5`` (``helmsman run --format hdf5``), and ``summary.json``.  The figures imitate the plots of J. J. Uhrin's 1976 NPS
thesis: black-and-white line plots, gridded, labelled axes with units, and a
title carrying the scenario name.

Conventions (earth frame): X is north, Y is east, both in ship lengths; the
heading psi is measured clockwise from north in degrees, so the bow direction
is (dX, dY) = (cos psi, sin psi).  Geographic plots put Y (east) on the
horizontal axis and X (north) on the vertical axis.
"""

import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.artist  # noqa: E402
import matplotlib.collections  # noqa: E402
import matplotlib.patches  # noqa: E402
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REQUIRED_COLUMNS = ("t_s",)
VESSEL_FIELDS = ("x_L", "y_L", "psi_deg", "u", "v", "r", "rudder_deg", "speed_kt")
DEFAULT_EVERY_S = 60.0
MAX_HULLS_PER_VESSEL = 2000

# Black-and-white line styles, one per vessel / series.
LINE_STYLES = [
    "-",
    "--",
    "-.",
    ":",
    (0, (8, 2, 1, 2, 1, 2)),
    (0, (1, 4)),
    (0, (12, 4)),
    (0, (4, 2, 4, 2, 1, 2)),
]


class RunError(Exception):
    """An input file is missing, unreadable or malformed."""

    def __init__(self, path, what):
        super().__init__("%s: %s" % (path, what))
        self.path = path
        self.what = what


# --------------------------------------------------------------------------
# Loading


def _load_timeseries(path):
    try:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
    except OSError as exc:
        raise RunError(path, "cannot read (%s)" % (exc.strerror or exc))
    except (UnicodeDecodeError, csv.Error) as exc:
        raise RunError(path, "not a readable CSV file (%s)" % exc)
    rows = [r for r in rows if any(cell.strip() for cell in r)]
    if not rows:
        raise RunError(path, "empty file (no header row)")
    header = [h.strip() for h in rows[0]]
    if any(h == "" for h in header):
        raise RunError(path, "header has an empty column name")
    seen = set()
    for h in header:
        if h in seen:
            raise RunError(path, "duplicate column '%s'" % h)
        seen.add(h)
    for name in REQUIRED_COLUMNS:
        if name not in seen:
            raise RunError(path, "missing required column '%s'" % name)
    data = rows[1:]
    if not data:
        raise RunError(path, "no data rows")
    try:  # every row complete and numeric (the usual case): one conversion
        values = np.array(data, dtype=float)
    except ValueError:
        values = None
    if values is None or values.shape != (len(data), len(header)):
        values = _parse_rows(path, header, data)
    columns = {h: values[:, j].copy() for j, h in enumerate(header)}
    if not np.all(np.isfinite(columns["t_s"])):
        raise RunError(path, "column 't_s' has non-finite values")
    return columns


def _parse_rows(path, header, data):
    """The rows as floats cell by cell, naming the first bad one (RunError)."""
    values = np.empty((len(data), len(header)), dtype=float)
    for i, row in enumerate(data):
        line = i + 2
        if len(row) != len(header):
            raise RunError(path, "line %d: %d fields, header has %d"
                           % (line, len(row), len(header)))
        for j, cell in enumerate(row):
            try:
                values[i, j] = float(cell)
            except ValueError:
                raise RunError(path, "line %d, column '%s': not a number: %r"
                               % (line, header[j], cell))
    return values


def _load_timeseries_h5(path):
    """The columns of a timeseries.h5 (`helmsman run --format hdf5`): one float64 dataset per
    column, the root attribute 'columns' giving their order."""
    try:
        import h5py
    except ImportError as exc:
        raise RunError(path, "reading HDF5 needs h5py (Debian: apt-get install python3-h5py): %s" % exc)
    try:
        with h5py.File(path, "r") as f:
            if "columns" not in f.attrs:
                raise RunError(path, "not a helmsman output file (no 'columns' attribute)")
            header = [n.decode() if isinstance(n, bytes) else str(n) for n in f.attrs["columns"]]
            columns = {}
            for h in header:
                if h not in f:
                    raise RunError(path, "the column '%s' listed in 'columns' has no dataset" % h)
                columns[h] = np.asarray(f[h][...], dtype=float)
    except OSError as exc:
        raise RunError(path, "cannot read as HDF5 (%s)" % exc)
    for name in REQUIRED_COLUMNS:
        if name not in columns:
            raise RunError(path, "missing required column '%s'" % name)
    if len(columns["t_s"]) == 0:
        raise RunError(path, "no data rows")
    if any(len(v) != len(columns["t_s"]) for v in columns.values()):
        raise RunError(path, "columns of different lengths")
    if not np.all(np.isfinite(columns["t_s"])):
        raise RunError(path, "column 't_s' has non-finite values")
    return columns


def timeseries_file(run_dir):
    """The recorded time series of a run directory: timeseries.csv, else timeseries.h5, else
    None."""
    for name in ("timeseries.csv", "timeseries.h5"):
        path = os.path.join(run_dir, name)
        if os.path.exists(path):
            return path
    return None


def load_timeseries(path):
    """The columns of a timeseries.csv or timeseries.h5 file: {name: float numpy array}."""
    if path.endswith((".h5", ".hdf5")):
        return _load_timeseries_h5(path)
    return _load_timeseries(path)


def _load_summary(path):
    try:
        with open(path) as fh:
            summary = json.load(fh)
    except OSError as exc:
        raise RunError(path, "cannot read (%s)" % (exc.strerror or exc))
    except (ValueError, UnicodeDecodeError) as exc:
        raise RunError(path, "not valid JSON (%s)" % exc)
    if not isinstance(summary, dict):
        raise RunError(path, "top level is not a JSON object")
    if not isinstance(summary.get("scenario"), str):
        raise RunError(path, "missing or non-string key 'scenario'")
    vessels = summary.get("vessels")
    if not isinstance(vessels, list):
        raise RunError(path, "missing or non-list key 'vessels'")
    for k, v in enumerate(vessels):
        if not isinstance(v, dict) or not isinstance(v.get("name"), str) or not v["name"]:
            raise RunError(path, "vessels[%d] has no string 'name'" % k)
        for key in ("length_L", "beam_L"):
            if key in v and (not isinstance(v[key], (int, float)) or isinstance(v[key], bool)
                             or not v[key] > 0):
                raise RunError(path, "vessels[%d].%s must be a positive number" % (k, key))
    return summary


def load_run(run_dir):
    """Return (columns, summary) for a run directory.

    columns maps each CSV header name (or HDF5 dataset of timeseries.h5, when the
    directory has no timeseries.csv) to a float numpy array; summary is the parsed
    summary.json object.  Raises RunError on any input problem.
    """
    path = timeseries_file(run_dir) or os.path.join(run_dir, "timeseries.csv")
    columns = load_timeseries(path)
    summary = _load_summary(os.path.join(run_dir, "summary.json"))
    return columns, summary


def load_run_summary(run_dir):
    """The parsed summary.json of a run directory.  Raises RunError."""
    return _load_summary(os.path.join(run_dir, "summary.json"))


# --------------------------------------------------------------------------
# Helpers


def vessel_names(columns, summary):
    """Vessels in summary order that have at least one column in the CSV."""
    names = []
    for v in summary.get("vessels", []):
        name = v["name"]
        if any(("%s.%s" % (name, f)) in columns for f in VESSEL_FIELDS):
            names.append(name)
    return names


def vessel_info(summary, name):
    for v in summary.get("vessels", []):
        if v.get("name") == name:
            return v
    return {}


def _col(columns, vessel, field):
    return columns.get("%s.%s" % (vessel, field))


def _style(k):
    return LINE_STYLES[k % len(LINE_STYLES)]


def _title(summary, what):
    return "%s: %s" % (summary.get("scenario", "?"), what)


def _set_title(ax, text):
    """The axes title at y = 1.0 (plus the usual pad), given explicitly. That is where
    matplotlib's automatic placement puts it when nothing is above the axes, as in every
    figure here (tick labels bottom and left, tick marks inward); the automatic placement
    measures the top of the x axis at every draw, 6-8 % of a figure's plotting time (the
    60 report figures of `helmsman reproduce` came out pixel for pixel the same)."""
    ax.set_title(text, y=1.0)


class _MinorGrid(matplotlib.artist.Artist):
    """The minor grid and the minor tick marks of a linear axes (AutoMinorLocator, ticks
    pointing in on all four sides), drawn as two line collections per axis.

    It is the picture of ``ax.minorticks_on()`` with a minor grid, without its cost:
    matplotlib makes a Tick of five artists for every minor tick, which took about a quarter
    of the plotting time of ``helmsman reproduce``. The positions are computed when the
    figure is drawn, after the final limits (and the equal aspect) are known."""

    GRID = dict(colors="0.85", linewidths=0.3, linestyles="-")

    def __init__(self, ax):
        super().__init__()
        self._ax = ax
        self.set_zorder(0.5)  # with the major grid, below the data (set_axisbelow)
        self.set_in_layout(False)

    def draw(self, renderer):
        ax = self._ax
        if not self.get_visible() or ax.bbox.width <= 0 or ax.bbox.height <= 0:
            return
        rc = matplotlib.rcParams
        for axis, transform, across_px, name in ((ax.xaxis, ax.get_xaxis_transform(), ax.bbox.height, "xtick"),
                                                 (ax.yaxis, ax.get_yaxis_transform(), ax.bbox.width, "ytick")):
            locator = matplotlib.ticker.AutoMinorLocator()
            locator.set_axis(axis)
            lo, hi = sorted(axis.get_view_interval())
            major = axis.get_majorticklocs()
            tol = 1e-9 * max(abs(hi - lo), 1e-300)
            locs = [v for v in locator() if lo - tol <= v <= hi + tol
                    and not np.any(np.abs(np.asarray(major) - v) <= tol)]
            if not locs:
                continue
            tick = renderer.points_to_pixels(rc[name + ".minor.size"]) / across_px  # axes fraction
            grid, marks = [], []
            for v in locs:
                grid.append([(v, 0.0), (v, 1.0)])
                marks += [[(v, 0.0), (v, tick)], [(v, 1.0), (v, 1.0 - tick)]]
            if axis is ax.yaxis:  # (x axes fraction, y data)
                grid = [[(a[1], a[0]) for a in seg] for seg in grid]
                marks = [[(a[1], a[0]) for a in seg] for seg in marks]
            for segs, style in ((grid, self.GRID),
                                (marks, dict(colors=rc[name + ".color"], linewidths=rc[name + ".minor.width"]))):
                lc = matplotlib.collections.LineCollection(segs, transform=transform, **style)
                lc.set_clip_on(False)
                lc.draw(renderer)


def _grid(ax):
    """Graph paper: a major and a minor grid, tick marks pointing in on all four sides."""
    ax.grid(True, which="major", color="0.6", linestyle="-", linewidth=0.4)
    ax.set_axisbelow(True)
    ax.tick_params(direction="in", which="both", top=True, right=True)
    if ax.xaxis.get_scale() == "linear" and ax.yaxis.get_scale() == "linear":
        ax.add_artist(_MinorGrid(ax))
    else:
        ax.minorticks_on()
        ax.grid(True, which="minor", color="0.85", linestyle="-", linewidth=0.3)


def _new_figure(nrows=1, height=None):
    if height is None:
        height = 4.2 if nrows == 1 else 3.3 * nrows
    fig, axes = plt.subplots(nrows, 1, figsize=(8.0, height), sharex=True, squeeze=False)
    return fig, [a[0] for a in axes]


PNG_OPTIONS = {"compress_level": 3}


def save_figure(fig, path, dpi=120):
    """Save fig as PNG at path atomically (via path + '.tmp'), then close it."""
    tmp = path + ".tmp"
    try:
        # zlib level 3, not PIL's default 6: the same pixels, files about 9 % larger (63 KB
        # instead of 58 KB), the PNG encoding 23 ms instead of 32 ms a figure (helmsman
        # reproduce draws 61 of them).
        fig.savefig(tmp, format="png", dpi=dpi, pil_kwargs=PNG_OPTIONS)
        os.replace(tmp, path)
    except Exception:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        plt.close(fig)
    return path


def _time_series_figure(columns, summary, series, ylabel, title):
    """series: list of (label, array).  Returns a figure or None."""
    series = [(lab, y) for lab, y in series if y is not None]
    if not series:
        return None
    t = columns["t_s"]
    fig, (ax,) = _new_figure()
    for k, (label, y) in enumerate(series):
        ax.plot(t, y, color="black", linestyle=_style(k), linewidth=1.2, label=label)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(ylabel)
    _set_title(ax, _title(summary, title))
    _grid(ax)
    ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# Hull outline


def hull_outline(x, y, psi_deg, length, beam):
    """Earth-frame (north, east) vertices of a pointed ship outline.

    (x, y) is the midships position (north, east), psi_deg the heading
    clockwise from north.  Body axes: xb forward, yb to starboard.
    """
    h, b = 0.5 * length, 0.5 * beam
    # Square-ish stern, parallel midbody, pointed bow.
    body = [
        (-h, -0.80 * b),
        (-0.42 * length, -b),
        (0.15 * length, -b),
        (0.35 * length, -0.65 * b),
        (h, 0.0),
        (0.35 * length, 0.65 * b),
        (0.15 * length, b),
        (-0.42 * length, b),
        (-h, 0.80 * b),
    ]
    c, s = math.cos(math.radians(psi_deg)), math.sin(math.radians(psi_deg))
    north = np.array([x + xb * c - yb * s for xb, yb in body])
    east = np.array([y + xb * s + yb * c for xb, yb in body])
    return north, east


def draw_hull(ax, x, y, psi_deg, length, beam, **kwargs):
    """Draw a hull outline on a geographic axes (east horizontal, north vertical)."""
    north, east = hull_outline(x, y, psi_deg, length, beam)
    style = dict(edgecolor="black", facecolor="white", linewidth=0.9, zorder=3)
    style.update(kwargs)
    patch = matplotlib.patches.Polygon(np.column_stack([east, north]), closed=True, **style)
    ax.add_patch(patch)
    return patch


def _hull_times(t, every):
    t = t[np.isfinite(t)]
    if t.size == 0:
        return np.array([])
    t0, t1 = float(np.min(t)), float(np.max(t))
    n = int(math.floor((t1 - t0) / every + 1e-9)) + 1
    n = max(1, min(n, MAX_HULLS_PER_VESSEL))
    return t0 + every * np.arange(n)


# --------------------------------------------------------------------------
# Figures


def plot_geographic(columns, summary, every=DEFAULT_EVERY_S):
    if not every > 0:
        raise ValueError("every must be positive")
    t = columns["t_s"]
    fig, (ax,) = _new_figure(height=7.5)
    fig.set_size_inches(7.5, 7.5)
    plotted = 0
    for k, name in enumerate(vessel_names(columns, summary)):
        x, y, psi = (_col(columns, name, f) for f in ("x_L", "y_L", "psi_deg"))
        if x is None or y is None:
            continue
        info = vessel_info(summary, name)
        length = float(info.get("length_L", 1.0))
        beam = float(info.get("beam_L", 0.144 * length))
        ax.plot(y, x, color="black", linestyle=_style(k), linewidth=1.1,
                label="%s track" % name if psi is not None else name)
        if psi is not None:
            ok = np.isfinite(t) & np.isfinite(x) & np.isfinite(y) & np.isfinite(psi)
            if np.count_nonzero(ok) >= 1:
                tt, xx, yy, pp = t[ok], x[ok], y[ok], psi[ok]
                order = np.argsort(tt, kind="stable")
                tt, xx, yy, pp = tt[order], xx[order], yy[order], pp[order]
                first = True
                for th in _hull_times(tt, every):
                    xi, yi, pi = (float(np.interp(th, tt, a)) for a in (xx, yy, pp))
                    hatch = None if k == 0 else ["////", "....", "\\\\\\\\", "xx"][(k - 1) % 4]
                    draw_hull(ax, xi, yi, pi, length, beam, hatch=hatch,
                              label=("%s hull (every %g s)" % (name, every)) if first else None)
                    first = False
        plotted += 1
    if plotted == 0:
        plt.close(fig)
        return None
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.margins(0.05)
    ax.set_xlabel("Y, east (ship lengths)")
    ax.set_ylabel("X, north (ship lengths)")
    _set_title(ax, _title(summary, "geographic plot"))
    _grid(ax)
    ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False, fontsize=8)
    fig.tight_layout()
    return fig


def plot_yaw(columns, summary):
    names = [n for n in vessel_names(columns, summary) if _col(columns, n, "psi_deg") is not None]
    if not names:
        return None
    t = columns["t_s"]
    two = len(names) == 2
    fig, axes = _new_figure(2 if two else 1)
    ax = axes[0]
    for k, name in enumerate(names):
        ax.plot(t, _col(columns, name, "psi_deg"), color="black", linestyle=_style(k),
                linewidth=1.2, label=name)
    ax.set_ylabel("heading psi (deg)")
    _set_title(ax, _title(summary, "yaw angle"))
    ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False)
    _grid(ax)
    if two:
        a, b = names
        d = _col(columns, a, "psi_deg") - _col(columns, b, "psi_deg")
        ax2 = axes[1]
        ax2.plot(t, d, color="black", linewidth=1.2, label="psi %s - psi %s" % (a, b))
        ax2.set_ylabel("yaw difference (deg)")
        ax2.legend(loc="best", frameon=True, edgecolor="black", fancybox=False)
        _grid(ax2)
    axes[-1].set_xlabel("time t (s)")
    fig.tight_layout()
    return fig


def plot_rudder(columns, summary):
    names = vessel_names(columns, summary)
    return _time_series_figure(columns, summary,
                               [(n, _col(columns, n, "rudder_deg")) for n in names],
                               "rudder angle delta (deg)", "rudder angle")


def plot_speed(columns, summary):
    names = vessel_names(columns, summary)
    return _time_series_figure(columns, summary,
                               [(n, _col(columns, n, "speed_kt")) for n in names],
                               "speed (kt)", "speed")


def relative_pairs(columns):
    """(A, B) pairs with both rel.A.B.ADX and rel.A.B.ADY columns, in CSV order."""
    pairs = []
    for c in columns:
        parts = c.split(".")
        if len(parts) == 4 and parts[0] == "rel" and parts[3] == "ADX":
            if "rel.%s.%s.ADY" % (parts[1], parts[2]) in columns:
                pairs.append((parts[1], parts[2]))
    return pairs


def separation_reference(columns, summary):
    """(A, B) for the computed separation: reference vessel (if given) and the next vessel."""
    names = [n for n in vessel_names(columns, summary)
             if all(_col(columns, n, f) is not None for f in ("x_L", "y_L"))]
    if len(names) < 2:
        return None
    ref = summary.get("reference_vessel")
    if ref in names and _col(columns, ref, "psi_deg") is not None:
        a = ref
    else:
        a = names[0]
    b = next(n for n in names if n != a)
    if _col(columns, a, "psi_deg") is None:
        return None
    return a, b


def compute_separation(columns, a, b):
    """Range and along/cross-track separation of B from A in A's axes (ship lengths)."""
    dx = _col(columns, b, "x_L") - _col(columns, a, "x_L")
    dy = _col(columns, b, "y_L") - _col(columns, a, "y_L")
    psi = np.radians(_col(columns, a, "psi_deg"))
    rng = np.hypot(dx, dy)
    adx = dx * np.cos(psi) + dy * np.sin(psi)
    ady = -dx * np.sin(psi) + dy * np.cos(psi)
    return rng, adx, ady


def plot_separation(columns, summary):
    if len(vessel_names(columns, summary)) < 2 and not relative_pairs(columns):
        return None
    t = columns["t_s"]
    pairs = relative_pairs(columns)
    if pairs:
        fig, (ax1, ax2) = _new_figure(2)
        for k, (a, b) in enumerate(pairs):
            lab = "%s from %s" % (b, a)
            ax1.plot(t, columns["rel.%s.%s.ADX" % (a, b)], color="black",
                     linestyle=_style(k), linewidth=1.2, label=lab)
            ax2.plot(t, columns["rel.%s.%s.ADY" % (a, b)], color="black",
                     linestyle=_style(k), linewidth=1.2, label=lab)
        axes = [ax1, ax2]
        _set_title(ax1, _title(summary, "relative position"))
    else:
        ref = separation_reference(columns, summary)
        if ref is None:
            return None
        a, b = ref
        rng, adx, ady = compute_separation(columns, a, b)
        fig, axes = _new_figure(3)
        ax0, ax1, ax2 = axes
        lab = "%s from %s" % (b, a)
        ax0.plot(t, rng, color="black", linewidth=1.2, label=lab)
        ax0.set_ylabel("range R (ship lengths)")
        ax1.plot(t, adx, color="black", linewidth=1.2, label=lab)
        ax2.plot(t, ady, color="black", linewidth=1.2, label=lab)
        _set_title(ax0, _title(summary, "relative position (in %s axes)" % a))
    ax1.set_ylabel("longitudinal DX (ship lengths)")
    ax2.set_ylabel("lateral DY (ship lengths)")
    for ax in axes:
        ax.axhline(0.0, color="black", linewidth=0.6)
        _grid(ax)
        ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False, fontsize=8)
    axes[-1].set_xlabel("time t (s)")
    fig.tight_layout()
    return fig


def plot_relative_track(columns, summary, every=DEFAULT_EVERY_S):
    """B's track in A's heading axes (lateral DY across, longitudinal DX up), equal scale.

    The geographic plot of a RAS approach spans tens of ship lengths along track and a
    fraction of one across, so at equal scale the approach cannot be seen; in A's axes it
    can. A is drawn at the origin, B's hull at intervals with its heading relative to A's.
    """
    ref = separation_reference(columns, summary)
    if ref is None:
        return None
    a, b = ref
    t = columns["t_s"]
    if "rel.%s.%s.ADX" % (a, b) in columns and "rel.%s.%s.ADY" % (a, b) in columns:
        adx, ady = columns["rel.%s.%s.ADX" % (a, b)], columns["rel.%s.%s.ADY" % (a, b)]
    else:
        _, adx, ady = compute_separation(columns, a, b)
    dpsi = _col(columns, b, "psi_deg")
    if dpsi is not None:
        dpsi = dpsi - _col(columns, a, "psi_deg")
    fig, (ax,) = _new_figure(height=7.5)
    fig.set_size_inches(7.5, 7.5)
    ia, ib = vessel_info(summary, a), vessel_info(summary, b)
    la, lb = float(ia.get("length_L", 1.0)), float(ib.get("length_L", 1.0))
    draw_hull(ax, 0.0, 0.0, 0.0, la, float(ia.get("beam_L", 0.144 * la)), linestyle="--",
              label="%s (reference, at the origin)" % a)
    ax.plot(ady, adx, color="black", linewidth=1.1, label="%s track in %s axes" % (b, a))
    if dpsi is not None:
        ok = np.isfinite(t) & np.isfinite(adx) & np.isfinite(ady) & np.isfinite(dpsi)
        if np.count_nonzero(ok) >= 1:
            first = True
            for th in _hull_times(t[ok], every):
                xi, yi, pi = (float(np.interp(th, t[ok], c[ok])) for c in (adx, ady, dpsi))
                draw_hull(ax, xi, yi, pi, lb, float(ib.get("beam_L", 0.144 * lb)), hatch="////",
                          label=("%s hull (every %g s)" % (b, every)) if first else None)
                first = False
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.margins(0.05)
    ax.set_xlabel("lateral DY, to %s's starboard (ship lengths)" % a)
    ax.set_ylabel("longitudinal DX, ahead of %s (ship lengths)" % a)
    _set_title(ax, _title(summary, "%s relative to %s" % (b, a)))
    _grid(ax)
    ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False, fontsize=8)
    fig.tight_layout()
    return fig


def interaction_groups(columns, summary):
    """{(model, vessel): {'X'|'Y'|'N': column}} for columns named <model>.<vessel>.<Y|N>."""
    vessels = {v["name"] for v in summary.get("vessels", [])}
    groups = {}
    for c in columns:
        parts = c.split(".")
        if len(parts) != 3:
            continue
        model, vessel, comp = parts
        if comp not in ("Y", "N") or vessel not in vessels:
            continue
        if model in vessels or model == "rel":
            continue
        groups.setdefault((model, vessel), {})[comp] = c
    for (model, vessel), comps in groups.items():
        x = "%s.%s.X" % (model, vessel)
        if x in columns:
            comps["X"] = x
    return groups


def plot_interaction(columns, summary):
    groups = interaction_groups(columns, summary)
    if not groups:
        return None
    t = columns["t_s"]
    fig, (axf, axm) = _new_figure(2)
    kf = km = 0
    for (model, vessel), comps in groups.items():
        for comp in ("X", "Y"):
            if comp in comps:
                axf.plot(t, columns[comps[comp]], color="black", linestyle=_style(kf),
                         linewidth=1.2, label="%s on %s: %s'" % (model, vessel, comp))
                kf += 1
        if "N" in comps:
            axm.plot(t, columns[comps["N"]], color="black", linestyle=_style(km),
                     linewidth=1.2, label="%s on %s: N'" % (model, vessel))
            km += 1
    _set_title(axf, _title(summary, "interaction force and moment"))
    axf.set_ylabel("force Y' (nondimensional)")
    axm.set_ylabel("moment N' (nondimensional)")
    for ax, n in ((axf, kf), (axm, km)):
        ax.axhline(0.0, color="black", linewidth=0.6)
        _grid(ax)
        if n:
            ax.legend(loc="best", frameon=True, edgecolor="black", fancybox=False, fontsize=8)
        else:
            ax.text(0.5, 0.5, "no data", transform=ax.transAxes, ha="center", va="center")
    axm.set_xlabel("time t (s)")
    fig.tight_layout()
    return fig


FIGURES = (
    ("geographic.png", "plot_geographic"),
    ("yaw.png", "plot_yaw"),
    ("rudder.png", "plot_rudder"),
    ("speed.png", "plot_speed"),
    ("separation.png", "plot_separation"),
    ("relative_track.png", "plot_relative_track"),
    ("interaction.png", "plot_interaction"),
)


def make_figures(columns, summary, every=DEFAULT_EVERY_S):
    """Yield (file name, figure or None) for every known figure."""
    for fname, func in FIGURES:
        f = globals()[func]
        takes_every = func in ("plot_geographic", "plot_relative_track")
        fig = f(columns, summary, every) if takes_every else f(columns, summary)
        yield fname, fig
