#!/usr/bin/python3
"""Learning curve of a train_sac run: training and evaluation return against samples.

    scripts/plot_learning_curve.py RUN_DIR_OR_METRICS.csv [--out FILE.png] [--title TEXT] [--mark STEP]

Reads RUN_DIR/metrics.csv (written by the learner loop), or a metrics CSV given directly, and
writes RUN_DIR/learning_curve.png (or --out). --mark draws a vertical line at a sample count
(e.g. the checkpoint that was shipped).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    ap.add_argument("--title", default="")
    ap.add_argument("--mark", type=float, action="append", default=[])
    a = ap.parse_args()
    path = a.run_dir if a.run_dir.endswith(".csv") else os.path.join(a.run_dir, "metrics.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_learning_curve: {path} does not exist (is {a.run_dir} a train_sac out_dir?)")
    steps, train, ev_steps, ev, ev_std, alpha, sps = [], [], [], [], [], [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            s = float(row["step"])
            steps.append(s)
            train.append(float(row["train_return"]))
            alpha.append(float(row["alpha"]))
            sps.append(float(row["samples_per_s"]))
            if not math.isnan(float(row["eval_return"])):
                ev_steps.append(s)
                ev.append(float(row["eval_return"]))
                ev_std.append(float(row["eval_std"]))
    if not steps:
        sys.exit(f"plot_learning_curve: {path} holds no rows yet")
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot(steps, train, color="0.6", lw=1, label="training episodes (mean of last 20)")
    if ev:
        ax.errorbar(ev_steps, ev, yerr=ev_std, color="C0", marker="o", ms=3, lw=1.5, capsize=2,
                    label="evaluation (deterministic, mean ± std)")
    for m in a.mark:
        for axis in (ax, ax2):
            axis.axvline(m, color="C3", ls="--", lw=1)
        ax.text(m, ax.get_ylim()[1], f" shipped: {m:,.0f}", color="C3", va="top", ha="left", fontsize=8)
    ax.set_ylabel("episodic return")
    ax.set_title(a.title or os.path.basename(os.path.abspath(a.run_dir)))
    ax.legend(loc="best")
    ax.grid(alpha=0.3)
    ax2.plot(steps, alpha, color="C1", lw=1)
    ax2.set_ylabel("temperature α")
    ax2.set_xlabel("environment samples")
    ax2.set_yscale("log")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    out = a.out or os.path.join(os.path.dirname(path), "learning_curve.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}: {len(steps)} rows, {len(ev)} evaluations, last eval "
          f"{ev[-1]:.1f}" if ev else f"wrote {out}: {len(steps)} rows, no evaluation yet")


if __name__ == "__main__":
    main()
