#!/usr/bin/python3
"""Figures for `helmsman reproduce`, plotted by one long-lived process.

Reads one request per line on stdin until it closes, and answers each on stdout:
  run DIR     the figures of a run directory that the report shows (REPORT_FIGURES, drawn
              by tools/plot's own functions; `tools/plot DIR` draws these and the rest);
              its messages go to DIR/plot.log, as `tools/plot DIR > DIR/plot.log` writes them
  optim DIR   DIR/optimizer_comparison.png (tools/plot_lib/optim_compare.py DIR); messages
              in DIR/optim_plot.log
Answers: "ok DIR" or "failed DIR". matplotlib is imported once for all the requests, which
is what makes this faster than one tools/plot process per directory.
"""
import contextlib
import io
import os
import runpy
import sys
import traceback

HERE = os.path.dirname(os.path.realpath(__file__))
PLOT_LIB = os.path.join(os.path.dirname(HERE), "plot_lib")
sys.path.insert(0, PLOT_LIB)


# The figures reproduction.md shows of each run (tools/reproduce/writers.cpp, WriteReport);
# tools/plot also draws interaction.png, which the report does not use.
REPORT_FIGURES = ("geographic.png", "relative_track.png", "separation.png", "yaw.png", "rudder.png", "speed.png")
EVERY_S = 60.0  # tools/plot's default interval between hull outlines


def plot_run(run_dir):
    import helmsman_plot as hp  # noqa: E402  (once, on the first request)

    columns, summary = hp.load_run(run_dir)
    for fname, func in hp.FIGURES:
        if fname not in REPORT_FIGURES:
            continue
        f = getattr(hp, func)
        takes_every = func in ("plot_geographic", "plot_relative_track")  # as hp.make_figures
        fig = f(columns, summary, EVERY_S) if takes_every else f(columns, summary)
        path = os.path.join(run_dir, fname)
        if fig is None:
            print("tools/plot: note: skipped %s (columns absent)" % fname, file=sys.stderr)
            continue
        hp.save_figure(fig, path)
        print("wrote %s" % path, flush=True)


def plot_optim(out_dir):
    argv = sys.argv
    sys.argv = [os.path.join(PLOT_LIB, "optim_compare.py"), out_dir]
    try:
        runpy.run_path(sys.argv[0], run_name="__main__")
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise RuntimeError("optim_compare.py exited with status %s" % exc.code)
    finally:
        sys.argv = argv


def main():
    try:  # at once: the import overlaps the computing of the first runs
        import helmsman_plot  # noqa: F401
    except ImportError:
        pass  # reported by the first request
    for line in sys.stdin:
        kind, _, target = line.rstrip("\n").partition(" ")
        if not target:
            continue
        log = os.path.join(target, "plot.log" if kind == "run" else "optim_plot.log")
        buf = io.StringIO()
        ok = True
        with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(buf):
            try:
                if kind == "run":
                    plot_run(target)
                elif kind == "optim":
                    plot_optim(target)
                else:
                    raise ValueError("unknown request %r" % kind)
            except Exception:  # noqa: BLE001  (reported in the log, the report goes on)
                traceback.print_exc()
                ok = False
        try:
            with open(log, "w") as f:
                f.write(buf.getvalue())
        except OSError:
            ok = False
        print("%s %s" % ("ok" if ok else "failed", target), flush=True)
        try:
            import matplotlib.pyplot as plt
            plt.close("all")
        except ImportError:
            pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
