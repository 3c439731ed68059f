#!/usr/bin/env python3
"""Tunes a heading autopilot written in Python on the nonlinear Mariner with scipy.optimize
(Nelder-Mead).

The autopilot is the class HeadingPID of heading_law.py beside this file, a guidance law of
`type: python` (plugins/guidance_python) in the scenario
mariner_nonlinear_heading_20_python.yaml: a 20 deg heading change at t = 10 s through the
rudder servo. Each evaluation loads the scenario with the candidate gains as set= overrides
of the law's params (guidance[0].params.Kp, guidance[0].params.Kd_s) and runs it; the law
is sampled every 0.04 T (0.83 s) by the C++ simulator, which calls its update() method.
(HeadingPID is the C++ heading_pid written in Python: mariner_nonlinear_heading_20.yaml,
with the C++ law, gives the same costs.)

    cost(Kp, Kd_s) = integral over t of |heading error| dt     (deg s)

from the recorded column heading_pid.error_deg (deg; the law's `id:` is heading_pid) and
t_s (s). The optimiser works on log(Kp), log(Kd_s), so that the gains stay positive; Kp is in rudder deg per deg of heading
error, Kd_s in rudder deg per deg/s of yaw rate.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_autopilot.py --maxiter 30 --out out/tune
"""
import argparse
import pathlib
import time

import numpy as np
from scipy.optimize import minimize

import helmsman

SCENARIO = pathlib.Path(__file__).resolve().parent / "mariner_nonlinear_heading_20_python.yaml"
START = {"Kp": 1.0, "Kd_s": 10.0}  # the scenario's own gains


def run(Kp, Kd_s):
    """One run with the given gains; returns the Result."""
    return helmsman.load(SCENARIO, set={"guidance[0].params.Kp": Kp, "guidance[0].params.Kd_s": Kd_s}).run()


def cost(res):
    """Integral of |heading error| over time, deg s (trapezoidal rule)."""
    return float(np.trapz(np.abs(res["heading_pid.error_deg"]), res["t_s"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maxiter", type=int, default=30, help="Nelder-Mead iterations (default 30)")
    ap.add_argument("--out", default="", help="directory for tune_autopilot.png (optional)")
    args = ap.parse_args()

    evaluations = []

    def objective(log_gains):
        Kp, Kd_s = np.exp(log_gains)
        J = cost(run(Kp, Kd_s))
        evaluations.append((Kp, Kd_s, J))
        return J

    t0 = time.perf_counter()
    x0 = np.log([START["Kp"], START["Kd_s"]])
    J0 = objective(x0)
    opt = minimize(objective, x0, method="Nelder-Mead",
                   options={"maxiter": args.maxiter, "xatol": 1e-3, "fatol": 1e-3})
    Kp, Kd_s = np.exp(opt.x)
    wall = time.perf_counter() - t0
    print(f"start: Kp = {START['Kp']:.3f}, Kd_s = {START['Kd_s']:.3f} s: cost {J0:.2f} deg s")
    print(f"tuned: Kp = {Kp:.3f}, Kd_s = {Kd_s:.3f} s: cost {opt.fun:.2f} deg s "
          f"({len(evaluations)} runs, {opt.nit} iterations, {wall:.1f} s)")

    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        out = pathlib.Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for label, (p, d) in (("start", (START["Kp"], START["Kd_s"])), ("tuned", (Kp, Kd_s))):
            res = run(p, d)
            ax1.plot(res["t_s"], res["ship.psi_deg"], label=f"{label}: Kp {p:.2f}, Kd_s {d:.1f} s")
            ax2.plot(res["t_s"], res["ship.rudder_servo.delta_deg"], label=label)
        ax1.plot(res["t_s"], res["heading_pid.psi_ref_deg"], "k:", label="reference")
        ax1.set_ylabel("heading psi (deg)")
        ax2.set_ylabel("rudder angle delta (deg)")
        ax2.set_xlabel("time t (s)")
        for ax in (ax1, ax2):
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
        ax1.set_title("Nonlinear Mariner, a Python heading autopilot tuned by Nelder-Mead (IAE)")
        fig.savefig(out / "tune_autopilot.png", dpi=100, bbox_inches="tight")
        print(f"wrote {out / 'tune_autopilot.png'}")

    if not opt.fun < J0:
        raise SystemExit(f"tune_autopilot: no improvement over the start ({opt.fun:.3f} >= {J0:.3f} deg s)")


if __name__ == "__main__":
    main()
