#!/usr/bin/python3
"""Figures of a reward analysis (analyse_reward DIR): feature ranking, attribution over a gait, fit.

    scripts/plot_attribution.py DIR [--episode E] [--start STEP] [--steps N] [--cycles C]
                                [--top K] [--features a,b,c,d]

Reads DIR/attributions.csv, ranking.csv, gait_events.csv (and summary.yaml for the titles) and
writes into DIR:
  attribution_ranking.png  (a) the feature groups and the top K dimensions by mean |attribution|
  attribution_gait.png     (b) the paper's Fig. 3 view: the attribution of the top four dimensions
                           over a walking sequence of one episode, with vertical lines at touchdown
                           (solid) and lift-off (dashed) of the left (blue) and right (red) foot
  vdn_fit.png              (c) the value decomposition against r_theta on every step
By default (b) shows the longest episode, from its first step, for `--cycles` gait cycles (the
median touchdown-to-touchdown time of a foot; 150 steps when the episode has too few touchdowns).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

LEG_COLOUR = {"left": "tab:blue", "right": "tab:red"}
EVENT_STYLE = {"touchdown": "-", "liftoff": "--"}


def read_csv(path, what):
    if not os.path.exists(path):
        sys.exit(f"plot_attribution: {path} does not exist (is the folder an analyse_reward output? {what})")
    with open(path) as f:
        return list(csv.DictReader(f))


def read_summary(path):
    try:
        import yaml
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except Exception:  # the titles only lose their numbers
        return {}


def plot_ranking(ranking, top, out, title):
    groups = [r for r in ranking if r["level"] == "group"]
    dims = [r for r in ranking if r["level"] == "dimension"][:top]
    fig, axes = plt.subplots(1, 2, figsize=(12, max(4.0, 0.32 * max(len(groups), len(dims)) + 1.5)))
    for ax, rows, label in ((axes[0], groups, "feature group"), (axes[1], dims, f"top {len(dims)} dimensions")):
        names = [f"{r['name']} [{r['unit']}]" for r in rows][::-1]
        mean_abs = [float(r["mean_abs"]) for r in rows][::-1]
        mean = [float(r["mean"]) for r in rows][::-1]
        colours = ["tab:green" if m >= 0 else "tab:purple" for m in mean]
        y = range(len(rows))
        ax.barh(y, mean_abs, color=colours, alpha=0.8)
        ax.scatter([abs(m) for m in mean], y, marker="|", color="k", s=120, zorder=3)
        ax.set_yticks(list(y))
        ax.set_yticklabels(names, fontsize=8)
        ax.set_xlabel("mean |attribution| (reward units)")
        ax.set_title(label)
        ax.grid(axis="x", alpha=0.3)
    axes[1].legend(handles=[
        Line2D([0], [0], color="tab:green", lw=6, label="raises r on average"),
        Line2D([0], [0], color="tab:purple", lw=6, label="lowers r on average"),
        Line2D([0], [0], color="k", marker="|", lw=0, markersize=12, label="|mean attribution|")],
        loc="lower right", fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def gait_cycle(events, step_dt):
    """median time between touchdowns of the same foot, or None"""
    gaps = []
    for leg in ("left", "right"):
        t = sorted(e["time"] for e in events if e["leg"] == leg and e["event"] == "touchdown")
        gaps += [b - a for a, b in zip(t, t[1:]) if b - a > step_dt]
    if not gaps:
        return None
    gaps.sort()
    return gaps[len(gaps) // 2]


def plot_gait(rows, events, features, a, out, title):
    episodes = {}
    for r in rows:
        episodes.setdefault(int(r["episode"]), []).append(r)
    episode = a.episode if a.episode is not None else max(episodes, key=lambda e: len(episodes[e]))
    if episode not in episodes:
        sys.exit(f"plot_attribution: episode {episode} is not in the analysis (episodes: {sorted(episodes)})")
    seq = [r for r in episodes[episode] if int(r["step"]) >= a.start]
    if not seq:
        sys.exit(f"plot_attribution: episode {episode} has no step >= {a.start}")
    t = [float(r["time"]) for r in seq]
    step_dt = (t[-1] - t[0]) / max(1, len(t) - 1) if len(t) > 1 else 0.03
    ev = [dict(e, time=float(e["time"]), step=int(e["step"])) for e in events if int(e["episode"]) == episode]
    if a.steps:
        n = a.steps
        span = f"{n} steps"
    else:
        cycle = gait_cycle(ev, step_dt)
        n = int(math.ceil(a.cycles * cycle / step_dt)) + 1 if cycle else 150
        span = f"{a.cycles:g} gait cycles of {cycle:.2f} s" if cycle else "150 steps (too few touchdowns for a gait cycle)"
    if len(seq) < n:
        span += f" asked; the episode ends after {t[-1] - t[0]:.2f} s"
    seq, t = seq[:n], t[:n]
    t_end = t[-1]
    ev = [e for e in ev if t[0] <= e["time"] <= t_end]

    fig, axes = plt.subplots(len(features), 1, figsize=(10, 1.9 * len(features) + 1.0), sharex=True)
    if len(features) == 1:
        axes = [axes]
    for ax, name in zip(axes, features):
        key = "attr." + name
        if key not in seq[0]:
            sys.exit(f"plot_attribution: no feature '{name}' in attributions.csv")
        ax.plot(t, [float(r[key]) for r in seq], color="k", lw=1.4)
        ax.axhline(0.0, color="0.6", lw=0.6)
        for e in ev:
            ax.axvline(e["time"], color=LEG_COLOUR[e["leg"]], ls=EVENT_STYLE[e["event"]], lw=0.9, alpha=0.8)
        ax.set_ylabel(name.replace(".", "\n", 1), fontsize=8)
        ax.grid(alpha=0.25)
    axes[-1].set_xlabel(f"time in episode {episode} (s)")
    handles = [Line2D([0], [0], color=LEG_COLOUR[leg], ls=EVENT_STYLE[kind], label=f"{leg} {kind}")
               for leg in ("left", "right") for kind in ("touchdown", "liftoff")]
    axes[0].legend(handles=handles, loc="upper right", fontsize=7, ncol=4)
    note = "" if ev else " (no gait events in this window)"
    fig.suptitle(f"{title}\nattribution of the top {len(features)} features, {span}{note}", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return episode, len(seq)


def plot_fit(rows, out, summary):
    r = [float(x["r_theta"]) for x in rows]
    f = [float(x["vdn"]) for x in rows]
    held = [x.get("held_out", "0") == "1" for x in rows]
    fig, ax = plt.subplots(figsize=(5.5, 5.0))
    ax.scatter([a for a, h in zip(r, held) if not h], [b for b, h in zip(f, held) if not h], s=6, alpha=0.5,
               label="fitted episodes")
    if any(held):
        ax.scatter([a for a, h in zip(r, held) if h], [b for b, h in zip(f, held) if h], s=6, alpha=0.6,
                   color="tab:orange", label="held-out episodes")
    lo, hi = min(r + f), max(r + f)
    ax.plot([lo, hi], [lo, hi], color="k", lw=0.8, label="F = r")
    ax.set_xlabel("r_theta")
    ax.set_ylabel("value decomposition F(x)")
    fit = summary.get("fit", {})
    parts = []
    if isinstance(fit.get("holdout_random"), dict):
        parts.append(f"random split R² {fit['holdout_random']['r2']:.4f}")
    if isinstance(fit.get("holdout_episodes"), dict):
        parts.append(f"held-out episodes R² {fit['holdout_episodes']['r2']:.4f}")
    ax.set_title("fit of the value decomposition" + ("\n" + ", ".join(parts) if parts else ""), fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", help="an analyse_reward output folder")
    ap.add_argument("--episode", type=int, help="episode of the gait figure (default: the longest)")
    ap.add_argument("--start", type=int, default=0, help="first step of the gait figure")
    ap.add_argument("--steps", type=int, help="steps in the gait figure (default: --cycles gait cycles)")
    ap.add_argument("--cycles", type=float, default=4.0, help="gait cycles in the gait figure")
    ap.add_argument("--top", type=int, default=15, help="dimensions in the ranking figure")
    ap.add_argument("--features", help="comma-separated dimensions for the gait figure (default: the top four)")
    a = ap.parse_args()
    d = a.dir
    rows = read_csv(os.path.join(d, "attributions.csv"), "run analyse_reward BAG --reward R --out DIR first")
    ranking = read_csv(os.path.join(d, "ranking.csv"), "analyse_reward writes it")
    events = read_csv(os.path.join(d, "gait_events.csv"), "analyse_reward writes it")
    summary = read_summary(os.path.join(d, "summary.yaml"))
    if not rows:
        sys.exit(f"plot_attribution: {d}/attributions.csv has no rows")
    model = summary.get("model", {}).get("mixer", "?")
    base = summary.get("attribution", {}).get("baseline", "?")
    title = f"{os.path.basename(os.path.normpath(d))}: {model} approximation of r_theta, IG ({base} baseline)"

    plot_ranking(ranking, a.top, os.path.join(d, "attribution_ranking.png"), title)
    features = a.features.split(",") if a.features else [r["name"] for r in ranking if r["level"] == "dimension"][:4]
    episode, n = plot_gait(rows, events, features, a, os.path.join(d, "attribution_gait.png"), title)
    plot_fit(rows, os.path.join(d, "vdn_fit.png"), summary)
    print(f"plot_attribution: wrote {d}/attribution_ranking.png, attribution_gait.png (episode {episode}, "
          f"{n} steps: {', '.join(features)}), vdn_fit.png")


if __name__ == "__main__":
    main()
