#!/usr/bin/python3
"""Best cost against evaluations for the optimisers compared by `helmsman reproduce`:
reads DIR/optimizer_history.csv, writes DIR/optimizer_comparison.png (atomically)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from helmsman_plot import save_figure  # noqa: E402  (atomic PNG write, as every plot)


def main(out_dir):
    path = os.path.join(out_dir, "optimizer_history.csv")
    try:
        rows = list(csv.DictReader(open(path, newline="")))
    except OSError as exc:
        print("optim_compare: error: %s: %s" % (path, exc), file=sys.stderr)
        return 1
    problems = sorted({r["problem"] for r in rows})
    fig, axes = plt.subplots(1, len(problems), figsize=(6 * len(problems), 4.5), squeeze=False)
    styles = ["k-", "k--", "k:", "k-.", "k-"]
    for ax, prob in zip(axes[0], problems):
        algos = []
        for r in rows:
            if r["problem"] == prob and r["algorithm"] not in algos:
                algos.append(r["algorithm"])
        for k, a in enumerate(algos):
            pts = [(int(r["evaluations"]), float(r["best_cost"])) for r in rows if r["problem"] == prob and r["algorithm"] == a]
            ax.step([p[0] for p in pts], [p[1] for p in pts], styles[k % len(styles)], where="post",
                    linewidth=1.6 if k == 0 else 1.0, label=a)
        ax.set_yscale("log")
        ax.set_xlabel("cost evaluations")
        ax.set_ylabel("best cost so far")
        ax.set_title("%s: best cost against evaluations" % prob)
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, os.path.join(out_dir, "optimizer_comparison.png"), dpi=110)
    print("wrote %s" % os.path.join(out_dir, "optimizer_comparison.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
