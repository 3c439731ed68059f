#!/usr/bin/env python3
"""Reproduces two of Uhrin's (1976) thesis figures from Python with the helmsman package:

  fig_II_5_rudder.png   Fig. II-5, Computer Program #2: the rudder servo's responses to step
                        commands of +30, +25, ..., +5 deg from -30, -25, ..., -5 deg
                        (configs/uhrin1976/program02_rudder_fig_II_5.yaml; Table II-4)
  reference_turn.png    the reference ship's turn of Programs #6-#10: a 5 deg rudder pulse
                        for 35 <= T < 36 (configs/uhrin1976/reference_turn.yaml): heading,
                        rudder angle and track

    PYTHONPATH=build/python /usr/bin/python3 examples/python/reproduce_figure.py --out out/py_figures

Units: t in seconds, T = t u1 / L, rudder and heading in degrees (positive rudder turns the
ship to port, so the heading decreases), positions in ship lengths L.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import helmsman  # noqa: E402

CONFIGS = pathlib.Path(__file__).resolve().parents[2] / "configs" / "uhrin1976"


def fig_II_5(out_dir):
    """Fig. II-5: rudder angle delta (deg) against time (s) for the six step commands."""
    sc = helmsman.load(CONFIGS / "program02_rudder_fig_II_5.yaml")
    res = sc.run()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v in sc.vessels:
        name = v["name"]
        ax.plot(res["t_s"], res[f"{name}.rudder_deg"], label=name)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("rudder angle delta (deg)")
    ax.set_title("Fig. II-5: rudder servo step responses (Program #2)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    path = out_dir / "fig_II_5_rudder.png"
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    # The servo reaches each command: the last value is the commanded +30 ... +5 deg.
    finals = [float(res[f"{v['name']}.rudder_deg"][-1]) for v in sc.vessels]
    return path, finals


def reference_turn(out_dir):
    """The reference ship's turn: heading and rudder (deg) against T, and the track (L)."""
    res = helmsman.load(CONFIGS / "reference_turn.yaml", set={"time.t_end_T": 60}).run()
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(7, 9))
    ax1.plot(res["T"], res["A.psi_deg"])
    ax1.set_ylabel("heading psi (deg)")
    ax2.plot(res["T"], res["A.rudder_deg"], label="rudder")
    ax2.plot(res["T"], res["A.cmd.rudder_deg"], "--", label="command")
    ax2.set_ylabel("rudder angle delta (deg)")
    ax2.set_xlabel("nondimensional time T = t u1 / L")
    ax2.legend(fontsize=8)
    ax3.plot(res["A.y_L"], res["A.x_L"])
    ax3.set_xlabel("east y (ship lengths)")
    ax3.set_ylabel("north x (ship lengths)")
    ax3.set_aspect("equal", adjustable="datalim")
    for ax in (ax1, ax2, ax3):
        ax.grid(True, alpha=0.3)
    ax1.set_title("Reference ship: 5 deg rudder for 35 <= T < 36")
    fig.tight_layout()
    path = out_dir / "reference_turn.png"
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return path, float(res["A.psi_deg"][-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out/python_figures", help="output directory for the PNG files")
    args = ap.parse_args()
    out_dir = pathlib.Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    path, finals = fig_II_5(out_dir)
    print(f"{path}: final rudder angles (deg) " + ", ".join(f"{d:.2f}" for d in finals))
    path, psi = reference_turn(out_dir)
    print(f"{path}: heading at T = 60: {psi:.2f} deg")


if __name__ == "__main__":
    main()
