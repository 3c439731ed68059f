"""Figures of a `helmsman sweep` directory (results.csv, summary.json):

- two inputs on a grid: a heat map of every metric over them (sweep_<metric>.png);
- one input: every metric against it (sweep_lines.png);
- Monte Carlo / Latin hypercube (or any other design): a histogram and the empirical CDF of
  every metric (sweep_distributions.png).
Failed cases are left out (their count is in the title).
"""
import csv
import math
import os


class SweepError(Exception):
    pass


def is_sweep_dir(d):
    return os.path.exists(os.path.join(d, "results.csv")) and os.path.isdir(os.path.join(d, "journal"))


def load(d):
    path = os.path.join(d, "results.csv")
    try:
        with open(path, newline="") as f:
            r = list(csv.reader(f))
    except OSError as exc:
        raise SweepError("%s: cannot read (%s)" % (path, exc.strerror or exc))
    if len(r) < 2:
        raise SweepError("%s: no cases" % path)
    head, rows = r[0], r[1:]
    try:
        st = head.index("status")
    except ValueError:
        raise SweepError("%s: no status column: not a sweep results table" % path)
    metric_cols = [i for i, c in enumerate(head) if c.startswith(("final.", "max_abs.", "cost."))]
    input_cols = list(range(1, metric_cols[0] if metric_cols else st))
    ok = [row for row in rows if row[st] == "ok"]
    return head, ok, len(rows) - len(ok), input_cols, metric_cols


def _num(x):
    try:
        return float(x)
    except ValueError:
        return math.nan


def figures(d):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    head, rows, nfail, inputs, metrics = load(d)
    name = os.path.basename(os.path.normpath(d))
    # the inputs that vary (seed columns vary too, but are not axes)
    varying = [i for i in inputs if len(set(r[i] for r in rows)) > 1 and not head[i].endswith(".seed")]
    numeric = [i for i in varying if all(not math.isnan(_num(r[i])) for r in rows)]
    out = []
    values = {i: sorted(set(_num(r[i]) for r in rows)) for i in numeric}
    is_grid = len(numeric) == 2 and len(rows) == len(values[numeric[0]]) * len(values[numeric[1]])
    if is_grid:
        xi, yi = numeric[1], numeric[0]
        xs, ys = values[xi], values[yi]
        for m in metrics:
            z = [[math.nan] * len(xs) for _ in ys]
            for r in rows:
                z[ys.index(_num(r[yi]))][xs.index(_num(r[xi]))] = _num(r[m])
            fig, ax = plt.subplots(figsize=(6.4, 4.8))
            im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis",
                           extent=[xs[0], xs[-1], ys[0], ys[-1]] if len(xs) > 1 and len(ys) > 1 else None)
            fig.colorbar(im, ax=ax, label=head[m])
            ax.set_xlabel(head[xi])
            ax.set_ylabel(head[yi])
            ax.set_title("%s: %s (%d cases, %d failed)" % (name, head[m], len(rows), nfail))
            out.append(("sweep_%s.png" % head[m].replace("/", "_"), fig))
    elif len(numeric) == 1:
        xi = numeric[0]
        fig, axs = plt.subplots(len(metrics), 1, figsize=(6.4, 2.2 * len(metrics)), sharex=True, squeeze=False)
        srt = sorted(rows, key=lambda r: _num(r[xi]))
        for ax, m in zip(axs[:, 0], metrics):
            ax.plot([_num(r[xi]) for r in srt], [_num(r[m]) for r in srt], "o-")
            ax.set_ylabel(head[m], fontsize=7)
            ax.grid(True, alpha=0.3)
        axs[-1, 0].set_xlabel(head[xi])
        axs[0, 0].set_title("%s (%d cases, %d failed)" % (name, len(rows), nfail))
        out.append(("sweep_lines.png", fig))
    fig, axs = plt.subplots(len(metrics), 2, figsize=(8, 2.2 * len(metrics)), squeeze=False)
    for k, m in enumerate(metrics):
        v = sorted(x for x in (_num(r[m]) for r in rows) if math.isfinite(x))
        axs[k, 0].hist(v, bins=max(5, min(40, int(math.sqrt(len(v))) + 1)), color="tab:blue")
        axs[k, 0].set_ylabel(head[m], fontsize=7)
        axs[k, 1].step(v, [(i + 1) / len(v) for i in range(len(v))], where="post")
        axs[k, 1].set_ylim(0, 1)
        axs[k, 1].grid(True, alpha=0.3)
    axs[0, 0].set_title("histogram")
    axs[0, 1].set_title("empirical CDF")
    fig.suptitle("%s (%d cases, %d failed)" % (name, len(rows), nfail))
    fig.tight_layout()
    out.append(("sweep_distributions.png", fig))
    return out
