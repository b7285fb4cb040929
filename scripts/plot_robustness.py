#!/usr/bin/python3
"""Heat maps of robustness sweeps (eval_robustness's robustness.yaml), one panel per policy.

    scripts/plot_robustness.py RESULT.yaml [RESULT.yaml ...] --out FIGURE.png [--labels a,b]

Rows: the sweeps of the plan; columns: their levels in order (each cell names its level); colour:
the fall rate over the level's episodes (white 0, dark red 1); a cell with no fall but a mean
per-step r_I below 0.75 x 0.9 (the expert bar) is hatched. Right of each row: its envelope, the
fall-free range of levels around the nominal one. The title of each panel names the policy, the
episodes per level and the commit; the machine is in the corner. Also prints a Markdown table of
the envelopes of every policy side by side.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap  # noqa: E402

BAR = 0.75 * 0.9


def load(path):
    with open(path) as f:
        data = yaml.safe_load(f)
    if not data or "sweeps" not in data:
        sys.exit(f"plot_robustness: {path} is not an eval_robustness result (no 'sweeps'); "
                 "run eval_robustness POLICY --out DIR and pass DIR/robustness.yaml")
    return data


def fmt(v):
    return f"{v:g}"


def panel(ax, data, label):
    sweeps = data["sweeps"]
    width = max(len(s["levels"]) for s in sweeps)
    cmap = LinearSegmentedColormap.from_list("falls", ["#ffffff", "#f4a582", "#b2182b", "#67001f"])
    for row, s in enumerate(sweeps):
        envelope = s.get("envelope")
        for col, lv in enumerate(s["levels"]):
            rate = lv["falls"] / max(1, lv["episodes"])
            ax.add_patch(plt.Rectangle((col, row), 1, 1, facecolor=cmap(rate), edgecolor="#999999", lw=0.5,
                                       hatch="//" if rate == 0 and lv["mean_step_r_i"] < BAR else None))
            ax.text(col + 0.5, row + 0.5, fmt(lv["level"]), ha="center", va="center", fontsize=7,
                    color="white" if rate > 0.6 else "black")
        if envelope is None:
            ax.text(width + 0.1, row + 0.5, "falls at nominal" if s["levels"] else "", va="center", fontsize=7,
                    color="#b2182b")
        else:
            ax.text(width + 0.1, row + 0.5, f"[{fmt(envelope[0])}, {fmt(envelope[1])}]", va="center", fontsize=7)
    ax.set_xlim(0, width + 1.6)
    ax.set_ylim(len(sweeps), 0)
    ax.set_yticks([r + 0.5 for r in range(len(sweeps))])
    ax.set_yticklabels([f"{s['name']} ({s['unit']})" if s["unit"] else s["name"] for s in sweeps], fontsize=7)
    ax.set_xticks([])
    for side in ("top", "right", "bottom"):
        ax.spines[side].set_visible(False)
    ax.set_title(f"{label}\n{data['episodes_per_level']} episodes per level, commit {data['commit']}", fontsize=8)


def figure(data, labels, out):
    """the heat maps of the results `data` (loaded with load), one panel per label, written to `out` (PNG)"""
    rows = max(len(d["sweeps"]) for d in data)
    fig, axes = plt.subplots(1, len(data), figsize=(5.2 * len(data), 0.32 * rows + 1.4), squeeze=False)
    for ax, d, label in zip(axes[0], data, labels):
        panel(ax, d, label)
    fig.suptitle("Fall rate per perturbation level (white: never falls; hatched: no fall but below the r_I bar)\n"
                 "right of each row: the fall-free envelope around the nominal level", fontsize=8)
    fig.text(0.01, 0.005, data[0].get("machine", ""), fontsize=6, color="#666666")
    fig.tight_layout(rect=(0, 0.02, 1, 0.93))
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def envelope_cell(sweep):
    """the envelope of one sweep as the table prints it ("lo–hi unit", or "falls at nominal")"""
    if sweep.get("envelope") is None:
        return "falls at nominal"
    e = sweep["envelope"]
    return f"{fmt(e[0])}–{fmt(e[1])} {sweep['unit']}"


def envelope_table(data, labels):
    """the Markdown table of the envelopes of every policy side by side, as a list of lines"""
    names = [s["name"] for s in data[0]["sweeps"]]
    lines = ["| sweep | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for name in names:
        cells = []
        for d in data:
            s = next((x for x in d["sweeps"] if x["name"] == name), None)
            cells.append("–" if s is None else envelope_cell(s))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def aim_lines(data, labels):
    """one line per result with an aim: met, or the sweeps it missed"""
    lines = []
    for d, label in zip(data, labels):
        if "aim" in d:
            missed = [a["sweep"] for a in d["aim"] if not a["met"]]
            lines.append(f"aim {label}: " + ("met" if not missed else "missed on " + ", ".join(missed)))
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", required=True)
    parser.add_argument("--labels", default="")
    args = parser.parse_args()
    data = [load(p) for p in args.results]
    labels = args.labels.split(",") if args.labels else [os.path.basename(d["policy"]) for d in data]
    if len(labels) != len(data):
        sys.exit("plot_robustness: --labels needs one label per result")
    figure(data, labels, args.out)
    print(f"plot_robustness: wrote {args.out}")
    # the envelopes side by side
    for line in envelope_table(data, labels) + aim_lines(data, labels):
        print(line)


if __name__ == "__main__":
    main()
