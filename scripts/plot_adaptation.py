#!/usr/bin/python3
"""Figures and a table of an adaptation study (stage four) from its run folders.

Speed, travel, lateral motion, ground forces, zero-shot transfer and learning curves of the runs that
scripts/run_study.py left in a study folder (studies/adaptation.yaml describes the study).

    scripts/plot_adaptation.py STUDY_DIR [--out DIR] [--zero-shot FILE.yaml ...]

STUDY_DIR (e.g. studies/adaptation) holds one folder per run, named TERRAIN-REWARD-sSEED, with
  run.yaml            terrain, reward, reward_terms, seed, samples, ... (run_study.py)
  evaluation.yaml     eval_adaptation on held-out maps of the run's own terrain (summary, per_episode)
  eval_<T>.yaml       the same on the extra terrain T, zero-shot (e.g. eval_sine.yaml)
  trace.csv           the first evaluation episode on the run's terrain, one row per 0.03 s control
                      step (trace_<T>.csv for eval_<T>.yaml)
  metrics.csv         the training log of train_sac
Every file is optional: a figure whose runs lack what it needs is skipped with a note.
--out defaults to docs/figures/adaptation under the repository root (the parent of scripts/); a
relative --out is taken from the current directory. --zero-shot adds eval_adaptation outputs of
policies that are not part of the study (e.g. the flat-ground expert on rough terrain) as extra
rows "zero-shot (<policy file name>)" of the table, keyed by the file's `terrain`, and as a grey
"flat policy, zero-shot" bar in speed_table.png (and in zero_shot_<T>.png when its terrain is T).

Writes into DIR (dpi 120):
  speed_table.png       mean sagittal CoM speed per terrain and reward, with the paper's values
  travel_distance.png   sagittal travel over time of the first held-out episode, one panel per terrain
  lateral.png           CoM path in the ground plane and the lateral-velocity std per reward, on the
                        terrain with the most rewards (gravel on a tie): the regulariser's effect
  grf.png               both feet's vertical ground forces over the first 4 s, flight phases shaded,
                        on that terrain for hand, hand_reg, hand_learned, hand_learned_reg
  zero_shot_<T>.png     for every extra terrain T (e.g. sine): falls and speed of the policies
                        trained elsewhere, grouped by training terrain and reward
  learning_curves.png   training (and evaluation) return against environment samples per terrain
  table.md              one row per terrain and reward (also printed)

Definitions (those of eval_adaptation, src/analysis/locomotion_metrics.cpp):
  mean sagittal speed   sum of the CoM x-velocity over the steps walked / the nominal episode length
                        (600 steps): the steps a fallen robot did not walk count 0 (the paper's)
  speed while walking   the same sum / the steps walked
  travel                CoM x at the last step - CoM x at the reset (m); the travel figure plots
                        com_x - com_x of the trace's first row, against time
  final lateral drift   |CoM y - CoM y at the reset| at the last step (m)
  lateral-velocity std  standard deviation of the CoM y-velocity over the steps walked (m/s)
  flight fraction       fraction of the steps walked with both feet's vertical force below the
                        evaluation's flight_force (10 N unless evaluation.yaml says otherwise)
Statistics: each run (seed) contributes one value, its summary mean over the N held-out maps;
bars and table cells are the mean over seeds +- the half width of the 95 % Student-t interval
over seeds (t quantile with n - 1 degrees of freedom; half width 0 for a single seed). Rows of
--zero-shot files are one policy: their interval is eval_adaptation's, over its episodes.
"""
import argparse
import csv
import math
import os
import re
import sys
import textwrap

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import EngFormatter  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
DEFAULT_OUT = os.path.join("docs", "figures", "adaptation")
DPI = 120
DT = 0.03                 # control period (s), the spacing of the trace rows
GRF_STEPS = 133           # ~4 s of ground forces
DEFAULT_FLIGHT_FORCE = 10.0

TERRAIN_ORDER = ["random", "gradual", "gravel"]   # then any other, alphabetically
REWARD_ORDER = ["hand", "hand_learned", "hand_reg", "hand_learned_reg", "hand_learned_x05"]
GRF_REWARDS = ["hand", "hand_reg", "hand_learned", "hand_learned_reg"]
REWARD_COLOUR = {"hand": "tab:blue", "hand_learned": "tab:orange", "hand_reg": "tab:green",
                 "hand_learned_reg": "tab:red", "hand_learned_x05": "tab:purple"}
SPARE_COLOURS = ["tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]
ZERO_SHOT_COLOUR = "0.6"
ZERO_SHOT_LABEL = "flat policy, zero-shot"
FOOT_COLOUR = {"left": "tab:blue", "right": "tab:orange"}
TERM_SYMBOL = {"hand": r"r_h", "learned": r"r_\theta", "regulariser": r"r_v"}

# the paper's mean sagittal speeds (m/s), one run each: "baseline" = r_h, "adaptive" = r_h + r_theta
PAPER_SPEED = {"hand": {"random": 0.2617, "gradual": 0.3970, "gravel": 0.4132},
               "hand_learned": {"random": 0.6249, "gradual": 0.8015, "gravel": 0.9106}}

RUN_NAME = re.compile(r"^(?P<terrain>[^-]+)-(?P<reward>.+)-s(?P<seed>\d+)$")
EXTRA_EVAL = re.compile(r"^eval_(?P<terrain>.+)\.yaml$")
ARTEFACTS = ("run.yaml", "evaluation.yaml", "trace.csv", "metrics.csv")

# table columns: summary key, header, decimals
TABLE_METRICS = [("mean_speed", "mean speed (m/s)", 3),
                 ("mean_speed_walking", "speed walking (m/s)", 3),
                 ("travel", "travel (m)", 2),
                 ("drift_final", "final lateral drift (m)", 3),
                 ("lateral_velocity_std", "lateral-velocity std (m/s)", 3),
                 ("flight_fraction", "flight fraction", 3)]


def note(msg):
    print(f"[plot_adaptation] {msg}")


def die(msg):
    sys.stderr.write(f"plot_adaptation: error: {msg}\n")
    sys.exit(1)


# ---------------------------------------------------------------------------------------------------
# statistics

T975 = [12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157,
        2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922,
        2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831,
        2.048407, 2.045230, 2.042272]


def t_quantile_975(dof):
    """two-sided 95 % quantile of Student's t with dof degrees of freedom"""
    if dof < 1:
        return float("nan")
    if dof <= len(T975):
        return T975[dof - 1]
    z, v = 1.959963985, float(dof)  # Cornish-Fisher expansion, exact to 1e-6 beyond 30 dof
    return (z + (z ** 3 + z) / (4 * v) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * v ** 2)
            + (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / (384 * v ** 3))


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def interval(values):
    """(mean, 95 % half width, n) of the finite values; half width 0 for one value, NaN mean for none"""
    v = [float(x) for x in values if finite(x)]
    if not v:
        return float("nan"), float("nan"), 0
    mean = sum(v) / len(v)
    if len(v) < 2:
        return mean, 0.0, 1
    sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1))
    return mean, t_quantile_975(len(v) - 1) * sd / math.sqrt(len(v)), len(v)


def fmt_pm(mean, half, digits):
    if not finite(mean):
        return "—"
    return f"{mean:.{digits}f} ± {half:.{digits}f}" if finite(half) else f"{mean:.{digits}f}"


# ---------------------------------------------------------------------------------------------------
# reading

def load_yaml(path, required=False):
    """the mapping in a YAML file; None (with a note) when it is missing or broken, unless required"""
    if not os.path.isfile(path):
        if required:
            die(f"{path} does not exist")
        return None
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        if required:
            die(f"{path} is not readable YAML: {e}")
        note(f"ignoring {path}: not readable YAML ({e.__class__.__name__})")
        return None
    if not isinstance(doc, dict):
        if required:
            die(f"{path} does not hold a YAML mapping")
        note(f"ignoring {path}: not a YAML mapping")
        return None
    return doc


def read_columns(path):
    """the columns of a CSV file as float arrays by name; None when the file is missing or empty"""
    if not os.path.isfile(path):
        return None
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error) as e:
        note(f"ignoring {path}: {e}")
        return None
    if not rows:
        return None

    def num(s):
        try:
            return float(s)
        except (TypeError, ValueError):
            return float("nan")
    return {k: np.array([num(r.get(k)) for r in rows]) for k in rows[0] if k is not None}


class Evaluation:
    """one eval_adaptation output: the summary of N episodes of one policy on one terrain"""

    def __init__(self, path, doc):
        self.path = path
        self.doc = doc
        self.summary = doc.get("summary") if isinstance(doc.get("summary"), dict) else {}
        self.per_episode = doc.get("per_episode") if isinstance(doc.get("per_episode"), list) else []
        self.terrain = str(doc.get("terrain", ""))
        ff = doc.get("flight_force")
        self.flight_force = float(ff) if finite(ff) else DEFAULT_FLIGHT_FORCE
        episodes = doc.get("episodes")
        if not finite(episodes):
            episodes = len(self.per_episode) or (self.summary.get("length") or {}).get("n")
        self.episodes = int(episodes) if finite(episodes) else None
        falls = self.summary.get("falls")
        if not finite(falls) and self.per_episode:
            falls = sum(1 for e in self.per_episode if isinstance(e, dict) and e.get("fell"))
        self.falls = int(falls) if finite(falls) else None

    def mean(self, key):
        entry = self.summary.get(key)
        if isinstance(entry, dict) and finite(entry.get("mean")):
            return float(entry["mean"])
        return float("nan")

    def ci(self, key):
        entry = self.summary.get(key)
        if isinstance(entry, dict) and finite(entry.get("ci95")):
            return float(entry["ci95"])
        return float("nan")

    def first_fell(self):
        """whether the first episode (the one in the trace) ended by a fall; None when unknown"""
        if self.per_episode and isinstance(self.per_episode[0], dict) and "fell" in self.per_episode[0]:
            return bool(self.per_episode[0]["fell"])
        return None

    def policy_name(self):
        policy = self.doc.get("policy")
        return os.path.basename(str(policy)) if policy else os.path.basename(self.path)


class Run:
    """one run folder TERRAIN-REWARD-sSEED of the study"""

    def __init__(self, path, terrain, reward, seed, info):
        self.path = path
        self.name = os.path.basename(path)
        self.terrain, self.reward, self.seed = terrain, reward, seed
        self.info = info or {}
        doc = load_yaml(os.path.join(path, "evaluation.yaml"))
        self.evaluation = Evaluation(os.path.join(path, "evaluation.yaml"), doc) if doc else None
        self.extra = {}     # extra terrain -> Evaluation
        for f in sorted(os.listdir(path)):
            m = EXTRA_EVAL.match(f)
            if m and m.group("terrain") != terrain:
                doc = load_yaml(os.path.join(path, f))
                if doc:
                    self.extra[m.group("terrain")] = Evaluation(os.path.join(path, f), doc)
        self._traces = {}

    def trace(self, terrain=None):
        """columns of trace.csv (or trace_<terrain>.csv), the first episode only; None when missing"""
        if terrain not in self._traces:
            f = "trace.csv" if terrain in (None, self.terrain) else f"trace_{terrain}.csv"
            cols = read_columns(os.path.join(self.path, f))
            if cols is not None and "episode" in cols and len(cols["episode"]):
                keep = cols["episode"] == cols["episode"][0]
                cols = {k: v[keep] for k, v in cols.items()}
            if cols is not None and not all(k in cols for k in ("time", "com_x", "com_y")):
                note(f"ignoring {os.path.join(self.path, f)}: no time/com_x/com_y columns")
                cols = None
            self._traces[terrain] = cols
        return self._traces[terrain]

    def metrics(self):
        cols = read_columns(os.path.join(self.path, "metrics.csv"))
        if cols is not None and ("step" not in cols or "train_return" not in cols):
            note(f"ignoring {os.path.join(self.path, 'metrics.csv')}: no step/train_return columns")
            return None
        return cols

    def samples(self):
        s = self.info.get("samples")
        return int(s) if finite(s) else None


def find_runs(study):
    if not os.path.exists(study):
        die(f"study folder {study} does not exist (run scripts/run_study.py first?)")
    if not os.path.isdir(study):
        die(f"study folder {study} is not a folder")
    runs = []
    for entry in sorted(os.listdir(study)):
        path = os.path.join(study, entry)
        if not os.path.isdir(path):
            continue
        m = RUN_NAME.match(entry)
        info = load_yaml(os.path.join(path, "run.yaml"))
        if not m and not info:
            continue
        if not any(os.path.isfile(os.path.join(path, f)) for f in ARTEFACTS):
            note(f"ignoring {path}: none of {', '.join(ARTEFACTS)}")
            continue
        info = info or {}
        terrain = str(info.get("terrain") or (m.group("terrain") if m else ""))
        reward = str(info.get("reward") or (m.group("reward") if m else ""))
        seed = info.get("seed", m.group("seed") if m else None)
        try:
            seed = int(seed)
        except (TypeError, ValueError):
            note(f"ignoring {path}: no seed in run.yaml or in the folder name")
            continue
        if not terrain or not reward:
            note(f"ignoring {path}: no terrain/reward in run.yaml or in the folder name")
            continue
        runs.append(Run(path, terrain, reward, seed, info))
    if not runs:
        hint = (" (it looks like one run's folder: pass the folder above it)"
                if any(os.path.isfile(os.path.join(study, f)) for f in ARTEFACTS) else "")
        die(f"study folder {study} holds no run folders (TERRAIN-REWARD-sSEED with run.yaml, "
            f"evaluation.yaml, trace.csv or metrics.csv){hint}")
    return runs


def load_zero_shot(paths):
    out = []
    for p in paths:
        doc = load_yaml(p, required=True)
        if not isinstance(doc.get("summary"), dict) or not doc.get("terrain"):
            die(f"{p} is not an eval_adaptation output (it needs `terrain` and `summary`)")
        out.append(Evaluation(p, doc))
    return out


# ---------------------------------------------------------------------------------------------------
# grouping and labels

def order_key(known):
    return lambda name: (known.index(name), "") if name in known else (len(known), name)


def sort_terrains(names):
    return sorted(set(names), key=order_key(TERRAIN_ORDER))


def sort_rewards(names):
    return sorted(set(names), key=order_key(REWARD_ORDER))


def cell(runs, terrain, reward):
    return sorted((r for r in runs if r.terrain == terrain and r.reward == reward), key=lambda r: r.seed)


def lowest_seed(runs, terrain, reward, need):
    """the run of (terrain, reward) with the lowest seed for which need(run) holds, or None"""
    return next((r for r in cell(runs, terrain, reward) if need(r)), None)


class Style:
    """colours and legend labels of the rewards, from the runs' reward_terms"""

    def __init__(self, runs):
        self.terms = {}
        for r in runs:
            if r.reward not in self.terms and isinstance(r.info.get("reward_terms"), dict):
                self.terms[r.reward] = r.info["reward_terms"]
        spare = iter(SPARE_COLOURS * 4)
        self.colours = dict(REWARD_COLOUR)
        for w in sort_rewards(r.reward for r in runs):
            if w not in self.colours:
                self.colours[w] = next(spare)

    def colour(self, reward):
        return self.colours.get(reward, "k")

    def label(self, reward):
        terms = self.terms.get(reward)
        if not terms:
            return reward
        parts = []
        for name, spec in terms.items():
            sym = TERM_SYMBOL.get(name, r"r_{\mathrm{%s}}" % name.replace("_", r"\_"))
            w = spec.get("weight", 1.0) if isinstance(spec, dict) else 1.0
            parts.append(sym if finite(w) and w == 1 else f"{w:g}\\,{sym}")
        return f"{reward} (${' + '.join(parts)}$)"


def seed_values(runs, key, evaluation=lambda r: r.evaluation):
    """[(seed, value)] of the finite summary means of the runs' evaluations"""
    out = []
    for r in runs:
        e = evaluation(r)
        if e is not None and finite(e.mean(key)):
            out.append((r.seed, e.mean(key)))
    return out


def bars_with_seeds(ax, x, values, colour, width, label=None, **bar_kw):
    """a bar at the mean over seeds, the 95 % t interval as error bar and the seeds as dots"""
    mean, half, n = interval([v for _, v in values])
    ax.bar(x, mean, width, color=colour, yerr=half if n > 1 else None, capsize=3,
           error_kw={"lw": 1.2}, label=label, edgecolor="k", linewidth=0.5, **bar_kw)
    if n:
        jitter = np.linspace(-0.18, 0.18, n) * width if n > 1 else [0.0]
        ax.scatter(x + np.asarray(jitter), [v for _, v in values], s=12, color="k", zorder=3)
    return mean, half, n


def set_slots(ax, n, least=3):
    """x limits for n bars at 0 .. n-1, centred, as wide as `least` bars so that few bars stay slim"""
    half = max(n, least) / 2
    ax.set_xlim((n - 1) / 2 - half, (n - 1) / 2 + half)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def suptitle(fig, text, fontsize=11, legend=None):
    """a figure title wrapped to the figure's width, with an optional one-row legend under it; returns the
    figure fraction left above the panels (the top of tight_layout's rect)"""
    chars = int(fig.get_figwidth() * 72 / (0.55 * fontsize))
    lines = textwrap.wrap(text, chars)
    height = fig.get_figheight()
    fig.suptitle("\n".join(lines), fontsize=fontsize, y=1 - 0.08 / height, va="top")
    if not legend:
        return 1.0
    line = 1.2 * fontsize / 72      # inches per title line
    fig.legend(handles=legend, fontsize=8, loc="upper center", ncol=len(legend), frameon=False,
               bbox_to_anchor=(0.5, 1 - (0.1 + line * len(lines)) / height))
    return 1 - 0.3 / height         # tight_layout keeps the suptitle clear itself: room for the legend


def panel_grid(n, width=5.0, height=3.8, max_cols=3, **kw):
    cols = 2 if n == 4 and max_cols >= 2 else min(n, max_cols)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(max(8.5, width * cols), height * rows + 0.6), squeeze=False, **kw)
    flat = list(axes.flat)
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n]


def episodes_phrase(evaluations):
    ns = sorted({e.episodes for e in evaluations if e is not None and e.episodes})
    if not ns:
        return "N"
    return str(ns[0]) if len(ns) == 1 else f"{ns[0]}–{ns[-1]}"


# ---------------------------------------------------------------------------------------------------
# figures: each returns the written path, or a string starting with "skipped" and the reason

def fig_speed_table(runs, zero_shots, style, out_dir):
    evaluated = [r for r in runs if r.evaluation is not None and finite(r.evaluation.mean("mean_speed"))]
    zs = [z for z in zero_shots if finite(z.mean("mean_speed"))]
    if not evaluated and not zs:
        return "skipped: no run has an evaluation.yaml with summary.mean_speed"
    zs_names = sorted({z.policy_name() for z in zs})
    zs_hatch = dict(zip(zs_names, ["//", "\\\\", "xx", ".."] * 4))

    def zs_label(z):
        return ZERO_SHOT_LABEL if len(zs_names) == 1 else f"{ZERO_SHOT_LABEL} ({z.policy_name()})"

    terrains = sort_terrains([r.terrain for r in evaluated] + [z.terrain for z in zs])
    members = {t: [("run", w) for w in sort_rewards(r.reward for r in evaluated if r.terrain == t)]
               + [("zero", z) for z in zs if z.terrain == t] for t in terrains}
    slots = max(len(m) for m in members.values())
    width = min(0.8 / slots, 0.3)
    fig, ax = plt.subplots(figsize=(3.2 + min(13.0, max(5.0, 1.2 + len(terrains) * (0.5 + 0.3 * slots))), 5.2))
    handles, seen = {}, set()
    paper_drawn = False
    for i, t in enumerate(terrains):
        group = members[t]
        for j, (kind, item) in enumerate(group):
            x = i + (j - (len(group) - 1) / 2) * width
            if kind == "run":
                values = seed_values(cell(evaluated, t, item), "mean_speed")
                mean, half, n = bars_with_seeds(ax, x, values, style.colour(item), width * 0.92)
                top = mean + (half if n > 1 else 0)
                if item not in seen:
                    handles[item] = Patch(facecolor=style.colour(item), edgecolor="k", lw=0.5,
                                          label=style.label(item))
                    seen.add(item)
                paper = PAPER_SPEED.get(item, {}).get(t)
                if paper is not None:
                    ax.scatter(x, paper, marker="D", s=46, facecolors="none", edgecolors="k",
                               linewidths=1.3, zorder=4)
                    paper_drawn = True
                ax.text(x, top, f"n={n}\n", ha="center", va="bottom", fontsize=7, linespacing=0.9)
            else:
                mean, half = item.mean("mean_speed"), item.ci("mean_speed")
                ax.bar(x, mean, width * 0.92, color=ZERO_SHOT_COLOUR, hatch=zs_hatch[item.policy_name()],
                       edgecolor="k", linewidth=0.5, yerr=half if finite(half) else None, capsize=3)
                key = ("zero", item.policy_name())
                if key not in seen:
                    handles[key] = Patch(facecolor=ZERO_SHOT_COLOUR, hatch=zs_hatch[item.policy_name()],
                                         edgecolor="k", lw=0.5, label=zs_label(item))
                    seen.add(key)
    legend = [handles[w] for w in sort_rewards(k for k in handles if isinstance(k, str))]
    legend += [h for k, h in handles.items() if not isinstance(k, str)]
    legend.append(Line2D([0], [0], marker="o", color="k", lw=0, markersize=4, label="seeds"))
    if paper_drawn:
        legend.append(Line2D([0], [0], marker="D", markerfacecolor="none", markeredgecolor="k", lw=0,
                             markersize=7, label="paper (single run)"))
    ax.set_xticks(range(len(terrains)))
    ax.set_xticklabels(terrains)
    ax.set_xlim(-0.6, len(terrains) - 0.4)
    ax.set_xlabel("terrain (held-out maps)")
    ax.set_ylabel("mean sagittal CoM speed (m/s)")
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]), top=ax.get_ylim()[1] * 1.08)
    ax.axhline(0, color="k", lw=0.6)
    ax.grid(axis="y", alpha=0.3)
    ax.set_title("Mean sagittal CoM speed per terrain and reward (fallen steps count 0)")
    ax.legend(handles=legend, fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    caption = (f"bar: mean over seeds of each seed's mean over {episodes_phrase(r.evaluation for r in evaluated)}"
               " held-out maps; error bar: 95 % Student-t interval over seeds (none for one seed)")
    if zs:
        caption += f"; {ZERO_SHOT_LABEL}: 95 % interval over its episodes"
    fig.text(0.01, 0.01, caption, fontsize=7, color="0.3", ha="left", va="bottom")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    return save(fig, out_dir, "speed_table.png")


def travel_line(ax, run, style, label_seed=True):
    tr = run.trace()
    t, x = tr["time"], tr["com_x"] - tr["com_x"][0]
    label = f"{run.reward} (seed {run.seed})" if label_seed else run.reward
    (line,) = ax.plot(t, x, color=style.colour(run.reward), lw=1.6, label=label)
    steps = run.evaluation.doc.get("episode_steps") if run.evaluation else None
    if finite(steps):    # the trace of a fallen episode ends before the nominal length
        fell = len(t) < steps
    else:
        fell = run.evaluation.first_fell() if run.evaluation else None
    if fell:
        ax.plot(t[-1], x[-1], marker="x", color=line.get_color(), markersize=8, mew=2)
    return fell


def fig_travel(runs, style, out_dir):
    has_trace = [r for r in runs if r.trace() is not None]
    if not has_trace:
        return "skipped: no run has a trace.csv"
    terrains = sort_terrains(r.terrain for r in has_trace)
    fig, axes = panel_grid(len(terrains), sharey=True)
    any_fell = False
    for ax, t in zip(axes, terrains):
        for w in sort_rewards(r.reward for r in has_trace if r.terrain == t):
            run = lowest_seed(has_trace, t, w, lambda r: True)
            any_fell |= bool(travel_line(ax, run, style))
        ax.set_title(f"{t}")
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    t_end = max(r.trace()["time"][-1] for r in has_trace)
    for ax in axes:
        ax.set_xlim(0, t_end * 1.02)     # one time axis for all panels
        if ax.get_subplotspec().is_first_col():
            ax.set_ylabel("sagittal travel $x - x_0$ (m)")
    suptitle(fig, "Sagittal travel distance over the first held-out episode (lowest seed of each reward)"
                 + ("; × = fall" if any_fell else ""), fontsize=11)
    fig.tight_layout()
    return save(fig, out_dir, "travel_distance.png")


def pick_terrain(runs):
    """the terrain with the most rewards that have a trace (else an evaluation); gravel on a tie"""
    def count(need):
        c = {}
        for r in runs:
            if need(r):
                c.setdefault(r.terrain, set()).add(r.reward)
        return {t: len(w) for t, w in c.items()}
    for need in (lambda r: r.trace() is not None, lambda r: r.evaluation is not None):
        c = count(need)
        if c:
            best = max(c.values())
            tied = [t for t in c if c[t] == best]
            return "gravel" if "gravel" in tied else sort_terrains(tied)[0]
    return None


def fig_lateral(runs, terrain, style, out_dir):
    here = [r for r in runs if r.terrain == terrain]
    traced = [r for r in here if r.trace() is not None]
    evaluated = [r for r in here if r.evaluation is not None and finite(r.evaluation.mean("lateral_velocity_std"))]
    if not traced and not evaluated:
        return "skipped: no run has a trace.csv or an evaluation.yaml with summary.lateral_velocity_std"
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12.5, 4.8), gridspec_kw={"width_ratios": [1.6, 1]})
    if traced:
        for w in sort_rewards(r.reward for r in traced):
            run = lowest_seed(traced, terrain, w, lambda r: True)
            tr = run.trace()
            ax.plot(tr["com_x"] - tr["com_x"][0], tr["com_y"] - tr["com_y"][0], color=style.colour(w), lw=1.5,
                    label=f"{w} (seed {run.seed})")
        ax.axhline(0, color="k", lw=0.6, ls=":")
        ax.legend(fontsize=8, loc="best")
    else:
        ax.text(0.5, 0.5, "no trace.csv", transform=ax.transAxes, ha="center", va="center", color="0.4")
    ax.set_xlabel("sagittal CoM travel $x - x_0$ (m)")
    ax.set_ylabel("lateral CoM displacement $y - y_0$ (m)")
    ax.set_title(f"CoM path on {terrain}, first held-out episode")
    ax.grid(alpha=0.3)
    if evaluated:
        rewards = sort_rewards(r.reward for r in evaluated)
        for i, w in enumerate(rewards):
            mean, half, n = bars_with_seeds(bx, i, seed_values(cell(evaluated, terrain, w), "lateral_velocity_std"),
                                            style.colour(w), 0.7)
            bx.text(i, mean + (half if n > 1 else 0), f"n={n}\n", ha="center", va="bottom", fontsize=7,
                    linespacing=0.9)
        set_slots(bx, len(rewards))
        bx.set_xticks(range(len(rewards)))
        bx.set_xticklabels(rewards, rotation=20, ha="right", fontsize=8)
        bx.set_ylim(0, bx.get_ylim()[1] * 1.1)
        bx.set_title(f"lateral-velocity std on {terrain} ({episodes_phrase(r.evaluation for r in evaluated)} maps)")
    else:
        bx.text(0.5, 0.5, "no evaluation.yaml", transform=bx.transAxes, ha="center", va="center", color="0.4")
        bx.set_title("lateral-velocity std")
    bx.set_ylabel("std of lateral CoM velocity (m/s)")
    bx.grid(axis="y", alpha=0.3)
    suptitle(fig, "Lateral motion (regulariser): bars = mean over seeds ± 95 % Student-t interval, dots = seeds",
                 fontsize=11)
    fig.tight_layout()
    return save(fig, out_dir, "lateral.png")


def flight_spans(time, flight):
    """(start, end) of each run of consecutive flight steps, each step covering ±dt/2 around its time"""
    spans, start = [], None
    for k, f in enumerate(flight):
        if f and start is None:
            start = k
        if start is not None and (not f or k == len(flight) - 1):
            end = k if f else k - 1
            spans.append((time[start] - DT / 2, time[end] + DT / 2))
            start = None
    return spans


def fig_grf(runs, terrain, style, out_dir):
    traced = [r for r in runs if r.terrain == terrain and r.trace() is not None
              and "force_left" in r.trace() and "force_right" in r.trace()]
    if not traced:
        return f"skipped: no run on {terrain} has a trace.csv with force_left/force_right"
    present = sort_rewards(r.reward for r in traced)
    rewards = [w for w in GRF_REWARDS if w in present] or present[:4]
    fig, axes = panel_grid(len(rewards), width=6.2, height=3.3, max_cols=2, sharey=True)
    threshold = None
    for ax, w in zip(axes, rewards):
        run = lowest_seed(traced, terrain, w, lambda r: True)
        tr = run.trace()
        n = min(GRF_STEPS, len(tr["time"]))
        t, fl, fr = tr["time"][:n], tr["force_left"][:n], tr["force_right"][:n]
        ff = run.evaluation.flight_force if run.evaluation else DEFAULT_FLIGHT_FORCE
        threshold = ff if threshold is None or threshold == ff else float("nan")
        for a, b in flight_spans(t, (fl < ff) & (fr < ff)):
            ax.axvspan(a, b, color="tab:red", alpha=0.25, lw=0)
        ax.plot(t, fl, color=FOOT_COLOUR["left"], lw=1.2)
        ax.plot(t, fr, color=FOOT_COLOUR["right"], lw=1.2)
        ax.axhline(ff, color="k", lw=0.6, ls=":")
        mean, half, k = interval(v for _, v in seed_values(cell(runs, terrain, w), "flight_fraction"))
        ff_text = (f"flight fraction {100 * mean:.1f} ± {100 * half:.1f} % ({k} seed{'s' * (k > 1)})" if k
                   else "flight fraction: no evaluation")
        ax.set_title(f"{w} (seed {run.seed}): {ff_text}", fontsize=9)
        ax.set_xlabel("time (s)")
        ax.set_xlim(0, GRF_STEPS * DT)
        ax.grid(alpha=0.3)
    for ax in axes:
        if ax.get_subplotspec().is_first_col():
            ax.set_ylabel("vertical ground force (N)")
    thr = f"{threshold:g} N" if finite(threshold) else "flight_force"
    legend = [Line2D([0], [0], color=FOOT_COLOUR["left"], label="left foot"),
              Line2D([0], [0], color=FOOT_COLOUR["right"], label="right foot"),
              Line2D([0], [0], color="k", lw=0.6, ls=":", label=f"flight threshold ({thr})"),
              Patch(color="tab:red", alpha=0.25, label=f"both feet < {thr} (flight)")]
    top = suptitle(fig, f"Vertical ground reaction forces on {terrain}, first {GRF_STEPS * DT:.0f} s of the first "
                   "held-out episode; flight fraction over all maps: mean over seeds ± 95 % t interval",
                   fontsize=10, legend=legend)
    fig.tight_layout(rect=(0, 0, 1, top))
    return save(fig, out_dir, "grf.png")


def fig_zero_shot(runs, extra, zero_shots, style, out_dir):
    tested = [r for r in runs if extra in r.extra]
    zs = [z for z in zero_shots if z.terrain == extra]
    if not tested and not zs:
        return f"skipped: no run has eval_{extra}.yaml"
    groups = [(t, w) for t in sort_terrains(r.terrain for r in tested)
              for w in sort_rewards(r.reward for r in tested if r.terrain == t)]
    n_groups = len(groups) + len(zs)
    fig, (ax, bx) = plt.subplots(2, 1, sharex=True, figsize=(min(16.0, max(8.5, 1.5 + 1.15 * n_groups)), 8.0))
    above = ax.get_xaxis_transform()    # x in data, y in axes fractions: the totals above the panel
    labels = []
    for i, (t, w) in enumerate(groups):
        rs = cell(tested, t, w)
        evs = [r.extra[extra] for r in rs]
        falls = [(r.seed, 100.0 * e.falls / e.episodes) for r, e in zip(rs, evs) if e.falls is not None and e.episodes]
        bars_with_seeds(ax, i, falls, style.colour(w), 0.7)
        ax.text(i, 1.02, falls_text(evs), transform=above, ha="center", va="bottom", fontsize=8)
        _, _, n = bars_with_seeds(bx, i, seed_values(rs, "mean_speed", lambda r: r.extra[extra]), style.colour(w), 0.7)
        home = interval(v for _, v in seed_values(rs, "mean_speed"))[0]
        if finite(home):
            bx.scatter(i, home, marker="_", s=500, color="k", linewidths=1.8, zorder=4)
        labels.append(f"on {t}:\n{w}\n({n} seed{'s' * (n != 1)})")
        if i and groups[i - 1][0] != t:     # a thin line between training terrains
            for a in (ax, bx):
                a.axvline(i - 0.5, color="0.5", lw=0.8, ls="--")
    if groups and zs:
        for a in (ax, bx):
            a.axvline(len(groups) - 0.5, color="0.5", lw=0.8, ls="--")
    for j, z in enumerate(zs):
        i = len(groups) + j
        if z.falls is not None and z.episodes:
            ax.bar(i, 100.0 * z.falls / z.episodes, 0.7, color=ZERO_SHOT_COLOUR, hatch="//", edgecolor="k", lw=0.5)
        ax.text(i, 1.02, falls_text([z]), transform=above, ha="center", va="bottom", fontsize=8)
        half = z.ci("mean_speed")
        bx.bar(i, z.mean("mean_speed"), 0.7, color=ZERO_SHOT_COLOUR, hatch="//", edgecolor="k", lw=0.5,
               yerr=half if finite(half) else None, capsize=3)
        labels.append(f"flat policy,\nzero-shot\n{z.policy_name()}")
    for a in (ax, bx):
        a.grid(axis="y", alpha=0.3)
        set_slots(a, n_groups)
    bx.set_xticks(range(n_groups))
    bx.set_xticklabels(labels, fontsize=7.5)
    bx.set_xlabel("training terrain: reward")
    ax.set_ylim(0, 100)
    ax.set_ylabel(f"falls on {extra} (% of episodes)")
    ax.set_title("falls (above the bars: falls / episodes over all seeds)", fontsize=10, pad=16)
    bx.set_ylabel(f"mean sagittal CoM speed on {extra} (m/s)")
    bx.set_ylim(min(0.0, bx.get_ylim()[0]), bx.get_ylim()[1] * 1.05)
    bx.axhline(0, color="k", lw=0.6)
    bx.set_title("mean sagittal speed (fallen steps count 0)", fontsize=10)
    handles = [Line2D([0], [0], marker="o", color="k", lw=0, markersize=4, label="seeds")]
    if groups:
        handles.append(Line2D([0], [0], marker="_", color="k", lw=0, markersize=16, mew=1.8,
                              label="mean speed on its own training terrain"))
    fig.legend(handles=handles, fontsize=8, loc="lower center", ncol=len(handles), frameon=False)
    n_ep = episodes_phrase([r.extra[extra] for r in tested] + zs)
    suptitle(fig, f"Zero-shot on {extra} ({n_ep} held-out maps per seed): bars = mean over seeds "
                 "± 95 % Student-t interval, dots = seeds", fontsize=11)
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    return save(fig, out_dir, f"zero_shot_{extra}.png")


def fig_learning_curves(runs, style, out_dir):
    logged = [(r, r.metrics()) for r in runs]
    logged = [(r, m) for r, m in logged if m is not None]
    if not logged:
        return "skipped: no run has a metrics.csv"
    terrains = sort_terrains(r.terrain for r, _ in logged)
    fig, axes = panel_grid(len(terrains), width=5.6, height=4.0)
    any_eval = False
    for ax, t in zip(axes, terrains):
        handles = []
        for w in sort_rewards(r.reward for r, _ in logged if r.terrain == t):
            colour = style.colour(w)
            seeds = sorted(((r, m) for r, m in logged if r.terrain == t and r.reward == w), key=lambda p: p[0].seed)
            for r, m in seeds:
                one = len(seeds) == 1     # a single seed is its own mean: drawn thick
                ax.plot(m["step"], m["train_return"], color=colour, lw=2.0 if one else 0.8, alpha=1 if one else 0.45,
                        marker="." if len(m["step"]) == 1 else None)
                ev = m.get("eval_return")
                if ev is not None and np.isfinite(ev).any():
                    ok = np.isfinite(ev)
                    ax.plot(m["step"][ok], ev[ok], color=colour, lw=0.8, ls="--", marker="o", ms=2.5, alpha=0.7)
                    any_eval = True
            if len(seeds) > 1:   # mean over seeds on the steps that every seed logged
                common = set(seeds[0][1]["step"])
                for _, m in seeds[1:]:
                    common &= set(m["step"])
                steps = np.array(sorted(common))
                if len(steps):
                    mean = np.mean([np.interp(steps, m["step"], m["train_return"]) for _, m in seeds], axis=0)
                    ax.plot(steps, mean, color=colour, lw=2.0, marker="." if len(steps) == 1 else None)
            n = len(seeds)
            handles.append(Line2D([0], [0], color=colour, lw=2.0, label=f"{w} ({n} seed{'s' * (n != 1)})"))
        ax.legend(handles=handles, fontsize=7, loc="best")
        ax.set_title(t)
        ax.set_xlabel("environment samples")
        ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        ax.grid(alpha=0.3)
    for ax in axes:
        if ax.get_subplotspec().is_first_col():
            ax.set_ylabel("episode return (the run's reward)")
    styles = [Line2D([0], [0], color="k", lw=0.8, alpha=0.6, label="training return, one seed"),
              Line2D([0], [0], color="k", lw=2.0, label="training return, mean over seeds")]
    if any_eval:
        styles.append(Line2D([0], [0], color="k", lw=0.8, ls="--", marker="o", ms=3,
                             label="evaluation return (held-out episodes), one seed"))
    top = suptitle(fig, "Learning curves (training return: mean of the recent training episodes; returns of "
                   "different rewards are not comparable)", fontsize=10, legend=styles)
    fig.tight_layout(rect=(0, 0, 1, top))
    return save(fig, out_dir, "learning_curves.png")


# ---------------------------------------------------------------------------------------------------
# table

def falls_text(evaluations):
    f = [e.falls for e in evaluations if e is not None and e.falls is not None and e.episodes]
    e = [e.episodes for e in evaluations if e is not None and e.falls is not None and e.episodes]
    return f"{sum(f)}/{sum(e)}" if e else "—"


def table(runs, zero_shots, extras, study):
    evaluations = [r.evaluation for r in runs if r.evaluation is not None]
    head = (["terrain", "reward", "seeds (n)", "samples", "falls"] + [h for _, h, _ in TABLE_METRICS]
            + [h for x in extras for h in (f"{x}: falls", f"{x}: mean speed (m/s)")])
    rows = []
    for t in sort_terrains([r.terrain for r in runs] + [z.terrain for z in zero_shots]):
        for w in sort_rewards(r.reward for r in runs if r.terrain == t):
            rs = cell(runs, t, w)
            ev = [r for r in rs if r.evaluation is not None]
            seeds_text = f"{len(ev)} ({', '.join(str(r.seed) for r in ev)})" if ev else "0"
            pending = [str(r.seed) for r in rs if r.evaluation is None]
            if pending:
                seeds_text += f"; not evaluated: {', '.join(pending)}"
            samples = sorted({r.samples() for r in rs if r.samples() is not None})
            row = [t, w, seeds_text, "/".join(f"{s:,}" for s in samples) or "—",
                   falls_text([r.evaluation for r in ev])]
            for key, _, digits in TABLE_METRICS:
                mean, half, _ = interval(v for _, v in seed_values(ev, key))
                row.append(fmt_pm(mean, half, digits))
            for x in extras:
                xs = [r for r in rs if x in r.extra]
                mean, half, _ = interval(v for _, v in seed_values(xs, "mean_speed", lambda r: r.extra[x]))
                row += [falls_text([r.extra[x] for r in xs]), fmt_pm(mean, half, 3)]
            rows.append(row)
        for z in (z for z in zero_shots if z.terrain == t):
            row = [t, f"zero-shot ({z.policy_name()}) †", "—", "—", falls_text([z])]
            row += [fmt_pm(z.mean(key), z.ci(key), digits) for key, _, digits in TABLE_METRICS]
            row += ["—", "—"] * len(extras)
            rows.append(row)
    lines = [f"Adaptation study `{study}`: mean ± 95 % Student-t interval over seeds; each seed's value is its "
             f"mean over {episodes_phrase(evaluations)} held-out maps (one seed: half width 0). "
             "falls: sum over seeds / episodes in all.", ""]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "|".join("---" for _ in head) + "|")
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    lines.append("")
    if zero_shots:
        lines.append("† a policy trained elsewhere (e.g. on flat ground), evaluated zero-shot on the row's terrain: "
                     "one policy, the interval is over its episodes.")
    lines.append("mean speed: CoM x-velocity summed over the steps walked / the nominal episode length "
                 "(a fall counts 0 for the rest); speed walking: / the steps walked; travel: final - initial "
                 "CoM x; final lateral drift: |y - y0| at the last step; flight fraction: share of steps with "
                 "both feet's vertical force below flight_force.")
    if extras:
        lines.append(", ".join(extras) + ": zero-shot on that terrain (eval_<terrain>.yaml), same statistics.")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------------

def figure_makers(runs, zero_shots, out_dir):
    """[(file name, make)] of every figure of the study, in the order main writes them; make() writes the figure
    into out_dir and returns its path, or a string starting with "skipped" and the reason"""
    style = Style(runs)
    extras = sorted({x for r in runs for x in r.extra})
    terrain = pick_terrain(runs)
    figures = [("speed_table.png", lambda: fig_speed_table(runs, zero_shots, style, out_dir)),
               ("travel_distance.png", lambda: fig_travel(runs, style, out_dir)),
               ("lateral.png", lambda: fig_lateral(runs, terrain, style, out_dir) if terrain
                else "skipped: no run has a trace.csv or an evaluation.yaml"),
               ("grf.png", lambda: fig_grf(runs, terrain, style, out_dir) if terrain
                else "skipped: no run has a trace.csv")]
    for x in sorted(set(extras) | {"sine"}):
        figures.append((f"zero_shot_{x}.png", lambda x=x: fig_zero_shot(runs, x, zero_shots, style, out_dir)))
    figures.append(("learning_curves.png", lambda: fig_learning_curves(runs, style, out_dir)))
    return figures


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 usage="%(prog)s STUDY_DIR [--out DIR] [--zero-shot FILE.yaml ...]")
    ap.add_argument("study", metavar="STUDY_DIR", help="the study's artefact folder, e.g. studies/adaptation")
    ap.add_argument("--out", metavar="DIR",
                    help=f"output folder (default: {DEFAULT_OUT} under the repository root)")
    ap.add_argument("--zero-shot", metavar="FILE.yaml", nargs="+", action="extend", default=[],
                    help="eval_adaptation outputs of policies outside the study (e.g. the flat expert)")
    a = ap.parse_args()

    runs = find_runs(a.study)
    zero_shots = load_zero_shot(a.zero_shot)
    out_dir = a.out or os.path.join(ROOT, DEFAULT_OUT)
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        die(f"cannot create the output folder {out_dir}: {e}")
    note(f"{len(runs)} runs in {a.study}: " + ", ".join(r.name for r in sorted(
        runs, key=lambda r: (order_key(TERRAIN_ORDER)(r.terrain), order_key(REWARD_ORDER)(r.reward), r.seed))))
    extras = sorted({x for r in runs for x in r.extra})
    for name, make in figure_makers(runs, zero_shots, out_dir):
        result = make()
        note(f"{name} {result}" if result.startswith("skipped") else f"wrote {result}")

    text = table(runs, zero_shots, extras, a.study)
    path = os.path.join(out_dir, "table.md")
    with open(path, "w") as f:
        f.write(text)
    print()
    print(text)
    note(f"wrote {path}")


if __name__ == "__main__":
    main()
