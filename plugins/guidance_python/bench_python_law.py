#!/usr/bin/env python3
"""Benchmark: the cost of a guidance law written in Python (GuidanceLaw `python`) against the
same law in C++ (`heading_pid`), from the helmsman package (README.md beside this file,
"Cost"). Not a test: it only measures.

The two scenarios of examples/python differ only in the law (heading_law.HeadingPID, which is
heading_pid written in Python, and heading_pid itself): a 250 s run of the nonlinear Mariner,
600 RK4 steps and 300 samples of the law (every 0.04 T). Each is run --repeat times; the
extra time per run of the Python scenario divided by the samples is the cost of one sample
(taking the GIL, building the context, the Python update() and record() calls).

    PYTHONPATH=build/python /usr/bin/python3 plugins/guidance_python/bench_python_law.py [--repeat 50]

The CLI's cost (one interpreter start-up and import per process) is measured with --cli.
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import time

import helmsman

ROOT = pathlib.Path(__file__).resolve().parents[2]
CPP = ROOT / "examples" / "python" / "mariner_nonlinear_heading_20.yaml"
PY = ROOT / "examples" / "python" / "mariner_nonlinear_heading_20_python.yaml"


def per_run(scenario, repeat):
    sc = helmsman.load(scenario)
    sc.run()  # warm up
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = sc.run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), res


def cli_wall(exe, scenario, repeat, out):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([exe, "-q", "run", str(scenario), "--out", out], check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=50)
    ap.add_argument("--cli", default="", help="the helmsman CLI, to time whole processes too")
    args = ap.parse_args()
    t_cpp, res = per_run(CPP, args.repeat)
    t_py, _ = per_run(PY, args.repeat)
    sc = helmsman.load(PY)
    samples = round(sc.t_end_T / 0.04) + 1  # period_T 0.04 from T = 0 to t_end_T
    rows = len(res)
    print(f"{res.steps} steps, {samples} law samples, {rows} recorded rows; median of {args.repeat} runs")
    print(f"C++ heading_pid:     {t_cpp * 1e3:8.3f} ms per run")
    print(f"Python HeadingPID:   {t_py * 1e3:8.3f} ms per run ({t_py / t_cpp:.2f} x)")
    print(f"extra per sample:    {(t_py - t_cpp) / samples * 1e6:8.2f} us "
          f"(update and record per sample: the scenario records every row)")
    if args.cli:
        out = os.path.join("/tmp", f"helmsman_bench_python_law_{os.getpid()}")
        c_cpp = cli_wall(args.cli, CPP, 10, out)
        c_py = cli_wall(args.cli, PY, 10, out)
        print(f"CLI process, C++ law:    {c_cpp * 1e3:8.1f} ms")
        print(f"CLI process, Python law: {c_py * 1e3:8.1f} ms (+{(c_py - c_cpp) * 1e3:.1f} ms: interpreter start, import)")


if __name__ == "__main__":
    main()
