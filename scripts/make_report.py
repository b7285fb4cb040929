#!/usr/bin/python3
"""The project's report (every table and figure), generated from the shipped artefacts alone.

    scripts/make_report.py [--out DIR] [--pipeline RUN_DIR] [--only-pipeline]

Reads the repository's committed result files -- nothing is trained or simulated -- and writes
  DIR/report.md        the report in Markdown; its figures are DIR/figures/*.png
  DIR/report.html      the same report in one self-contained file: CSS inline, every figure a base64
                       data URI, no external fetches; a small inline script checks on load that every
                       image decoded and every table has filled rows, and writes its verdict into the
                       element #report-check (test/report/test_report.py reads it in headless Chromium)
DIR defaults to docs/report under the repository root; a relative DIR is taken from the current
directory.

Artefacts read (each section says "not run" / names the gap when its files are missing):
  learning curves      config/policies/*_metrics.csv (+ *_provenance.yaml)
  expert vs IRL        config/policies/{expert,irl,expert_dr}_eval.yaml, *_provenance.yaml
  reward analysis      docs/figures/analysis/{summary,ranking}_<baseline>_baseline.{yaml,csv} and its PNGs,
                       config/rewards/reward_rank.yaml
  adaptation           studies/adaptation/<terrain>-<reward>-s<seed>/ (through scripts/plot_adaptation.py),
                       studies/zero_shot/*.yaml, the plan studies/adaptation.yaml
  robustness           docs/robustness/*/robustness.yaml (through scripts/plot_robustness.py)
  cost and timing      the provenance files' samples and wall time, docs/soak/summary_*.yaml,
                       docs/bench/*.yaml (benchmark results, where any are committed)
--pipeline RUN_DIR adds the seeds of a pipeline run (RUN_DIR/manifest.yaml, scripts/reproduce.py):
learning curves of every seed with their mean and 95 % band, the agents' table with intervals over
seeds, the IRL/expert ratio, the analysis rankings' spread over seeds and the run's adaptation
folder. Paths in the manifest are taken as absolute, else relative to RUN_DIR, else to the
repository root. --only-pipeline leaves the shipped artefacts' sections out.

The output depends on the artefacts only: no time of generation, no host name; the commits shown
are those the artefacts record ("unknown" where a file does not say). Statistics: mean over seeds
+- the half width of the 95 % Student-t interval (plot_adaptation.interval); one seed: the seed's
own value, and where a file gives one the interval over its evaluation episodes is named as such.
"""
import argparse
import base64
import csv
import glob
import html
import io
import os
import re
import shutil
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from PIL import Image  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_adaptation as pa  # noqa: E402
import plot_robustness as pr  # noqa: E402

DEFAULT_OUT = os.path.join("docs", "report")
MAX_WIDTH = 1400          # figures wider than this (pixels) are scaled down
FIG_DPI = 100

# The paper's figures (/work/shared/paper/infer-and-adapt.tex): both agents trained with 5e6 samples;
# episodic reward of the expert and of the IRL agent (their reward scale); the four features its
# reward analysis puts on top; the adaptation table is plot_adaptation.PAPER_SPEED.
PAPER_SAMPLES = 5_000_000
PAPER_EPISODIC = {"expert": 447.2, "irl": 482.87}
PAPER_TOP_FEATURES = [("CoM lateral velocity", "com_velocity.lateral"), ("pelvis pitch", "pelvis_pitch"),
                      ("left foot force", "foot_force.left"), ("right foot force", "foot_force.right")]
PAPER_TERRAIN_NAME = {"random": "perturbed (random)", "gradual": "gradual", "gravel": "gravel"}

AGENTS = [  # shipped agents: key (file prefix in config/policies), label, training
    ("expert", "expert", "SAC on r_I (stage one)"),
    ("irl", "IRL agent", "IPMD on r_θ (stage two)"),
    ("expert_dr", "randomised expert", "SAC on r_I, domain randomisation"),
]
ROBUSTNESS_LABEL = {"expert": "expert", "irl": "IRL agent", "expert_dr": "randomised expert"}
BASELINE_ORDER = ["zero", "mean"]
TERM_TEXT = {"hand": "r_h", "learned": "r_θ", "regulariser": "r_v"}


def note(msg):
    print(f"[make_report] {msg}")


def rel(path):
    """a path as the report names it: relative to the repository root where it lies inside it"""
    a = os.path.realpath(path)
    return os.path.relpath(a, ROOT) if a.startswith(ROOT + os.sep) else path


PROBLEMS = {}   # artefact path -> what is wrong with it (listed under "Gaps")


def lenient_yaml(text):
    """the top-level `key: value` lines of a file that is not valid YAML (one level of indented children
    under a key without a value), each value parsed as YAML where it parses and kept as text otherwise"""
    def value(v):
        v = re.sub(r"\s+#.*$", "", v).strip()
        try:
            return yaml.safe_load(v)
        except yaml.YAMLError:
            return v
    out, parent = {}, None
    for line in text.splitlines():
        m = re.match(r"^(\s*)([A-Za-z_][\w.-]*):(?:\s+(.*))?$", line)
        if not m or line.lstrip().startswith("#"):
            continue
        indent, key, v = m.group(1), m.group(2), m.group(3) or ""
        if not indent:
            stripped = re.sub(r"\s*#.*$", "", v).strip()
            out[key] = value(v) if stripped else {}
            parent = key if not stripped else None
        elif parent is not None and isinstance(out.get(parent), dict):
            out[parent][key] = value(v)
    return out


def localise(path):
    """a path an artefact recorded, as a file of this checkout: as it is when it exists (relative paths are
    package-relative); an absolute path of another checkout by the longest tail that exists under ROOT"""
    if not path:
        return path
    p = path if os.path.isabs(path) else os.path.join(ROOT, path)
    if os.path.exists(p) and (not os.path.isabs(path) or os.path.realpath(p).startswith(ROOT + os.sep)):
        return p
    parts = [x for x in os.path.normpath(path).split(os.sep) if x]
    for i in range(len(parts)):
        candidate = os.path.join(ROOT, *parts[i:])
        if os.path.exists(candidate):
            return candidate
    return p


def load_yaml(path):
    """the mapping in a YAML file, or None when it is missing or not a mapping; a file that is not valid YAML
    is read leniently (lenient_yaml) and named in PROBLEMS"""
    if not path or not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        note(f"ignoring {path}: {e}")
        return None
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1}: {getattr(e, 'problem', '')})" if mark else ""
        if rel(path) not in PROBLEMS:
            note(f"{path} is not valid YAML{where}: read leniently, line by line")
        PROBLEMS[rel(path)] = f"not valid YAML{where}; read leniently, its top-level `key: value` lines only"
        doc = lenient_yaml(text)
    return doc if isinstance(doc, dict) else None


def read_rows(path):
    if not path or not os.path.isfile(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def finite(x):
    return pa.finite(x)


def num(x, digits, unit=""):
    if not finite(x):
        return "n/a"
    return f"{x:.{digits}f}{unit}"


def pm(values, digits):
    """"mean ± half" over the finite values (95 % t interval); one value: the value alone"""
    mean, half, n = pa.interval(values)
    if n == 0:
        return "n/a"
    if n == 1:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} ± {half:.{digits}f}"


def count(n):
    return f"{int(n):,}" if finite(n) else "unknown"


def seed_sort(keys):
    return sorted(keys, key=lambda k: (0, int(k), "") if str(k).lstrip("-").isdigit() else (1, 0, str(k)))


def joined(values, empty="unknown"):
    vals = []
    for v in values:
        if v is None or v == "":
            continue
        v = str(v)
        if v not in vals:
            vals.append(v)
    return ", ".join(vals) if vals else empty


def prov(commit=None, samples=None, seeds=None, machine=None, sources=()):
    """the provenance of a table or figure, as its caption states it"""
    return {"commit": commit, "samples": samples, "seeds": seeds, "machine": machine, "sources": list(sources)}


def prov_text(p):
    def val(x):
        return "unknown" if x is None or x == "" else str(x)
    text = (f"Commit {val(p['commit'])}; budget {val(p['samples'])}; seeds {val(p['seeds'])}; "
            f"machine {val(p['machine'])}.")
    sources = []
    for s in p["sources"]:
        if s not in sources:
            sources.append(s)
    if sources:
        text += " From " + ", ".join(f"`{s}`" for s in sources) + "."
    return text


# ---------------------------------------------------------------------------------------------------
# the document: blocks rendered to Markdown and to HTML

def inline_html(text):
    t = html.escape(text, quote=False)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    t = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", t)
    return t


def md_cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def png_bytes(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=FIG_DPI, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def normalise_png(data):
    """the PNG flattened on white, at most MAX_WIDTH wide, in 256 colours: small and byte-stable"""
    im = Image.open(io.BytesIO(data))
    im.load()
    if im.mode in ("RGBA", "LA", "P"):
        im = im.convert("RGBA")
        bg = Image.new("RGB", im.size, "white")
        bg.paste(im, mask=im.getchannel("A"))
        im = bg
    else:
        im = im.convert("RGB")
    if im.width > MAX_WIDTH:
        im = im.resize((MAX_WIDTH, round(im.height * MAX_WIDTH / im.width)), Image.LANCZOS)
    im = im.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    out = io.BytesIO()
    im.save(out, format="PNG", optimize=True)
    return out.getvalue(), im.width, im.height


class Doc:
    def __init__(self):
        self.blocks = []
        self.n_table = 0
        self.n_figure = 0
        self.figure_names = set()

    def h(self, level, text, anchor):
        self.blocks.append(("h", level, text, anchor))

    def p(self, text):
        self.blocks.append(("p", text))

    def ul(self, items):
        if items:
            self.blocks.append(("ul", list(items)))

    def table(self, tid, title, header, rows, provenance, notes=None):
        """a table with an id (the test finds it by `<!-- table:ID -->` in the Markdown), a title,
        header and rows of strings, and its provenance; an empty table becomes a sentence"""
        if not rows:
            self.p(f"{title}: no rows (the artefacts hold none).")
            return
        self.n_table += 1
        rows = [[str(c) if str(c).strip() else "n/a" for c in r] for r in rows]
        self.blocks.append(("table", self.n_table, tid, title, list(header), rows, provenance, notes))

    def figure(self, fid, title, data, provenance):
        """a figure from PNG bytes; None (a figure that could not be made) becomes a sentence"""
        if data is None:
            self.p(f"{title}: not drawn (its artefacts are missing).")
            return
        self.n_figure += 1
        name = re.sub(r"[^a-z0-9_]+", "_", fid.lower())
        assert name not in self.figure_names, name
        self.figure_names.add(name)
        png, w, h = normalise_png(data)
        self.blocks.append(("figure", self.n_figure, name, title, png, w, h, provenance))

    # -- Markdown
    def markdown(self):
        out = []
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                out += [f"<a id=\"{b[3]}\"></a>", "", "#" * b[1] + " " + b[2], ""]
            elif kind == "p":
                out += [b[1], ""]
            elif kind == "ul":
                out += [f"- {item}" for item in b[1]] + [""]
            elif kind == "table":
                _, n, tid, title, header, rows, provenance, notes = b
                out += [f"**Table {n}.** {title} {prov_text(provenance)}", "", f"<!-- table:{tid} -->"]
                out.append("| " + " | ".join(md_cell(c) for c in header) + " |")
                out.append("|" + "|".join("---" for _ in header) + "|")
                out += ["| " + " | ".join(md_cell(c) for c in r) + " |" for r in rows]
                out.append("")
                if notes:
                    out += [notes, ""]
            elif kind == "figure":
                _, n, name, title, png, w, h, provenance = b
                out += [f"![Figure {n}: {name}](figures/{name}.png)", "",
                        f"**Figure {n}.** {title} {prov_text(provenance)}", ""]
        return "\n".join(out).rstrip("\n") + "\n"

    def write_figures(self, directory):
        os.makedirs(directory, exist_ok=True)
        keep = set()
        for b in self.blocks:
            if b[0] == "figure":
                path = os.path.join(directory, b[2] + ".png")
                keep.add(os.path.basename(path))
                with open(path, "wb") as f:
                    f.write(b[4])
        for stale in glob.glob(os.path.join(directory, "*.png")):
            if os.path.basename(stale) not in keep:
                os.remove(stale)

    # -- HTML
    def html(self, title):
        body = []
        for b in self.blocks:
            kind = b[0]
            if kind == "h":
                body.append(f"<h{b[1]} id=\"{b[3]}\">{inline_html(b[2])}</h{b[1]}>")
            elif kind == "p":
                body.append(f"<p>{inline_html(b[1])}</p>")
            elif kind == "ul":
                body.append("<ul>" + "".join(f"<li>{inline_html(i)}</li>" for i in b[1]) + "</ul>")
            elif kind == "table":
                _, n, tid, title_, header, rows, provenance, notes = b
                t = [f"<p class=\"caption\"><strong>Table {n}.</strong> {inline_html(title_)} "
                     f"<span class=\"prov\">{inline_html(prov_text(provenance))}</span></p>",
                     f"<table id=\"table-{tid}\">",
                     "<thead><tr>" + "".join(f"<th>{inline_html(c)}</th>" for c in header) + "</tr></thead>",
                     "<tbody>"]
                t += ["<tr>" + "".join(f"<td>{inline_html(c)}</td>" for c in r) + "</tr>" for r in rows]
                t.append("</tbody></table>")
                body.append("<div class=\"tablewrap\">" + "\n".join(t) + "</div>")
                if notes:
                    body.append(f"<p class=\"note\">{inline_html(notes)}</p>")
            elif kind == "figure":
                _, n, name, title_, png, w, h, provenance = b
                uri = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
                body.append(f"<figure id=\"figure-{name}\"><img alt=\"Figure {n}: {name}\" width=\"{w}\" "
                            f"height=\"{h}\" src=\"{uri}\"><figcaption><strong>Figure {n}.</strong> "
                            f"{inline_html(title_)} <span class=\"prov\">{inline_html(prov_text(provenance))}"
                            "</span></figcaption></figure>")
        return HTML_TEMPLATE.format(title=html.escape(title), body="\n".join(body), script=CHECK_SCRIPT)


HTML_TEMPLATE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
body {{ font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; font-size: 15px; line-height: 1.45;
       color: #1b1b1b; max-width: 1180px; margin: 2em auto; padding: 0 1.2em; }}
h1 {{ font-size: 1.7em; border-bottom: 2px solid #333; padding-bottom: .2em; }}
h2 {{ font-size: 1.35em; border-bottom: 1px solid #bbb; padding-bottom: .15em; margin-top: 2em; }}
h3 {{ font-size: 1.1em; margin-top: 1.6em; }}
code {{ font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: .88em; background: #f2f2f2;
        padding: 0 .2em; border-radius: 3px; }}
.tablewrap {{ overflow-x: auto; margin: 1em 0 1.4em; }}
table {{ border-collapse: collapse; font-size: .86em; }}
.caption {{ margin: 0 0 .4em; font-size: .92em; }}
th, td {{ border: 1px solid #c8c8c8; padding: .25em .5em; vertical-align: top; }}
th {{ background: #eceff3; text-align: left; }}
tbody tr:nth-child(even) {{ background: #fafafa; }}
figure {{ margin: 1.2em 0 1.8em; }}
figure img {{ max-width: 100%; height: auto; border: 1px solid #ddd; }}
figcaption {{ font-size: .9em; margin-top: .3em; }}
.prov {{ color: #555; font-size: .92em; }}
.note {{ font-size: .88em; color: #444; }}
#report-check {{ font-size: .8em; color: #777; border-top: 1px solid #ccc; margin-top: 3em; padding-top: .5em; }}
</style>
</head>
<body>
{body}
<div id="report-check" data-verdict="pending">report check: not run (it runs in a browser with JavaScript)</div>
<script>
{script}
</script>
</body>
</html>
"""

CHECK_SCRIPT = """(function () {
  function check() {
    var bad = [];
    var imgs = document.images;
    for (var i = 0; i < imgs.length; i++) {
      if (!imgs[i].complete || imgs[i].naturalWidth === 0) { bad.push("image not loaded: " + imgs[i].alt); }
    }
    var tables = document.getElementsByTagName("table");
    for (var t = 0; t < tables.length; t++) {
      var body = tables[t].tBodies.length ? tables[t].tBodies[0] : null;
      if (!body || body.rows.length === 0) { bad.push("table without body rows: " + tables[t].id); continue; }
      for (var r = 0; r < body.rows.length; r++) {
        var cells = body.rows[r].cells;
        for (var c = 0; c < cells.length; c++) {
          if (cells[c].textContent.trim() === "") {
            bad.push("empty cell: " + tables[t].id + " row " + (r + 1) + " column " + (c + 1));
          }
        }
      }
    }
    var v = document.getElementById("report-check");
    v.setAttribute("data-verdict", bad.length ? "FAIL" : "OK");
    v.setAttribute("data-images", String(imgs.length));
    v.setAttribute("data-tables", String(tables.length));
    v.textContent = "report check: " + (bad.length ? "FAIL: " + bad.join("; ") : "OK") + " (" + imgs.length +
      " images decoded, " + tables.length + " tables with filled rows)";
  }
  if (document.readyState === "complete") { check(); } else { window.addEventListener("load", check); }
})();"""


# ---------------------------------------------------------------------------------------------------
# shared readers

def provenance_files():
    out = {}
    for path in sorted(glob.glob(os.path.join(ROOT, "config", "policies", "*_provenance.yaml"))):
        doc = load_yaml(path)
        if doc:
            out[path] = doc
    return out


def provenance_of_policy(policy, provs):
    """(path, provenance document) of the shipped policy file `policy`, or (None, {})"""
    for path, doc in provs.items():
        arts = doc.get("artefacts") if isinstance(doc.get("artefacts"), dict) else {}
        if policy in (doc.get("artefact"), arts.get("policy")):
            return path, doc
    return None, {}


def provenance_of_reward(reward, provs):
    for path, doc in provs.items():
        arts = doc.get("artefacts") if isinstance(doc.get("artefacts"), dict) else {}
        if reward and arts.get("reward") and os.path.realpath(os.path.join(ROOT, arts["reward"])) == \
                os.path.realpath(reward if os.path.isabs(reward) else os.path.join(ROOT, reward)):
            return path, doc
    return None, {}


class Curve:
    """the columns of one metrics.csv"""

    def __init__(self, path):
        self.path = path
        self.cols = pa.read_columns(path) if path else None
        if self.cols is not None and ("step" not in self.cols or "eval_return" not in self.cols):
            note(f"ignoring {path}: no step/eval_return columns")
            self.cols = None

    def evals(self):
        """(steps, returns, std) of the rows with an evaluation"""
        c = self.cols
        ok = np.isfinite(c["eval_return"])
        std = c["eval_std"][ok] if "eval_std" in c else np.full(ok.sum(), np.nan)
        return c["step"][ok], c["eval_return"][ok], std

    def summary(self, shipped=None):
        """last evaluation, best evaluation and the evaluation at the shipped sample count"""
        steps, ret, std = self.evals()
        s = {"rows": len(self.cols["step"]), "last_step": float(self.cols["step"][-1]), "evaluations": len(steps)}
        if len(steps):
            s["last_eval"] = (float(steps[-1]), float(ret[-1]), float(std[-1]))
            b = int(np.argmax(ret))
            s["best_eval"] = (float(steps[b]), float(ret[b]))
            if finite(shipped):
                at = np.nonzero(steps == float(shipped))[0]
                if len(at):
                    s["at_shipped"] = float(ret[at[0]])
        return s


def curve_panel(ax, curves, title, mark=None):
    """one panel: a single run's evaluation return with its band (± std over evaluation episodes), or several
    seeds' curves with their mean and the 95 % t band over seeds on the steps every seed evaluated"""
    good = [(seed, c) for seed, c in curves if c.cols is not None]
    if len(good) == 1:
        seed, c = good[0]
        steps, ret, std = c.evals()
        ax.plot(c.cols["step"], c.cols["train_return"], color="0.65", lw=0.9, label="training return")
        ax.plot(steps, ret, color="C0", lw=1.6, marker="o", ms=2.5, label=f"evaluation return (seed {seed})")
        if np.isfinite(std).any():
            ax.fill_between(steps, ret - std, ret + std, color="C0", alpha=0.2,
                            label="± std over the evaluation episodes")
    else:
        common = None
        for i, (seed, c) in enumerate(good):
            steps, ret, _ = c.evals()
            ax.plot(steps, ret, color=f"C{i % 10}", lw=0.8, alpha=0.7, label=f"seed {seed}")
            common = set(steps.tolist()) if common is None else common & set(steps.tolist())
        if common:
            grid = np.array(sorted(common))
            per = []
            for _, c in good:
                steps, ret, _ = c.evals()
                per.append([float(ret[np.nonzero(steps == g)[0][0]]) for g in grid])
            stats = [pa.interval(v) for v in zip(*per)]
            mean = np.array([s[0] for s in stats])
            half = np.array([s[1] for s in stats])
            ax.plot(grid, mean, color="k", lw=2.0, label=f"mean of {len(good)} seeds")
            ax.fill_between(grid, mean - half, mean + half, color="k", alpha=0.15,
                            label="95 % t interval over seeds")
    if finite(mark):
        ax.axvline(mark, color="C3", ls="--", lw=1, label=f"shipped: {mark:,.0f} samples")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("environment samples")
    ax.set_ylabel("episodic return (r_I)")
    ax.xaxis.set_major_formatter(pa.EngFormatter(sep=""))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def curves_figure(panels):
    """panels: [(title, [(seed, Curve)], mark)] -> PNG bytes, or None when no curve has data"""
    panels = [p for p in panels if any(c.cols is not None for _, c in p[1])]
    if not panels:
        return None
    fig, axes = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 3.8), squeeze=False)
    for ax, (title, curves, mark) in zip(axes[0], panels):
        curve_panel(ax, curves, title, mark)
    fig.tight_layout()
    return png_bytes(fig)


def eval_columns():
    return ["falls", "mean length (steps)", "episodic r_I", "per-step r_I", "forward speed (m/s)"]


def eval_cells(docs):
    """the evaluation cells of one agent over its seeds' eval_imitation files (mean ± 95 % t over seeds)"""
    docs = [d for d in docs if d]
    if not docs:
        return ["n/a"] * 5
    falls = sum(int(d.get("falls", 0)) for d in docs)
    episodes = sum(int(d.get("episodes", 0)) for d in docs)
    return [f"{falls}/{episodes}", pm([d.get("mean_length") for d in docs], 1),
            pm([d.get("mean_episodic_return") for d in docs], 2), pm([d.get("mean_step_reward") for d in docs], 4),
            pm([d.get("forward_speed") for d in docs], 3)]


def reward_text(terms):
    if not isinstance(terms, dict) or not terms:
        return None
    parts = []
    for name, spec in terms.items():
        sym = TERM_TEXT.get(name, f"r_{name}")
        w = spec.get("weight", 1.0) if isinstance(spec, dict) else 1.0
        parts.append(sym if finite(w) and w == 1 else f"{w:g} {sym}")
    return " + ".join(parts)


# ---------------------------------------------------------------------------------------------------
# sections of the shipped artefacts

def shipped_agents():
    """[(key, label, training, eval path, eval doc, provenance path, provenance doc, metrics path)]"""
    out = []
    for key, label, training in AGENTS:
        ev = os.path.join(ROOT, "config", "policies", f"{key}_eval.yaml")
        pv = os.path.join(ROOT, "config", "policies", f"{key}_provenance.yaml")
        mt = os.path.join(ROOT, "config", "policies", f"{key}_metrics.csv")
        out.append((key, label, training, ev, load_yaml(ev), pv, load_yaml(pv) or {}, mt))
    known = {k for k, _, _ in AGENTS}
    for mt in sorted(glob.glob(os.path.join(ROOT, "config", "policies", "*_metrics.csv"))):
        key = os.path.basename(mt)[:-len("_metrics.csv")]
        if key not in known:
            ev = os.path.join(ROOT, "config", "policies", f"{key}_eval.yaml")
            pv = os.path.join(ROOT, "config", "policies", f"{key}_provenance.yaml")
            out.append((key, key, "unknown", ev, load_yaml(ev), pv, load_yaml(pv) or {}, mt))
    return out


def section_learning_curves(doc, agents):
    doc.h(2, "1. Learning curves", "learning-curves")
    have = [a for a in agents if os.path.isfile(a[7])]
    if not have:
        doc.p("Not run: no `config/policies/*_metrics.csv`.")
        return
    doc.p("Evaluation return (true r_I, deterministic policy) against environment samples, from each run's "
          "`metrics.csv`; the IRL agent never sees r_I. Each shipped run is one seed: its band is the standard "
          "deviation over that evaluation's episodes, not an interval over seeds (`--pipeline` adds seeds).")
    panels, rows, sources = [], [], []
    for key, label, training, _, _, pv, pdoc, mt in have:
        c = Curve(mt)
        if c.cols is None:
            continue
        seed = pdoc.get("seed", "unknown")
        randomised = any(isinstance(v, dict) and v.get("randomised") for k, v in pdoc.items()
                         if str(k).startswith("training_eval"))
        panels.append((f"{label}: {training}" + ("\n(evaluations on randomised episodes)" if randomised else ""),
                       [(seed, c)], pdoc.get("samples")))
        s = c.summary(pdoc.get("samples"))
        last = s.get("last_eval")
        best = s.get("best_eval")
        rows.append([label, str(seed), count(s["last_step"]), str(s["evaluations"]),
                     count(last[0]) if last else "n/a", num(last[1], 2) if last else "n/a",
                     num(last[2], 2) if last else "n/a", count(best[0]) if best else "n/a",
                     num(best[1], 2) if best else "n/a", count(pdoc.get("samples")),
                     num(s["at_shipped"], 2) if "at_shipped" in s else "not logged at that count",
                     str(pdoc.get("commit", "unknown"))])
        sources += [rel(mt), rel(pv)]
    p = prov(commit=joined(f"{a[1]} {a[6].get('commit', 'unknown')}" for a in have),
             samples=joined(f"{a[1]} {count(a[6].get('samples'))} samples shipped" for a in have),
             seeds=joined(f"{a[1]} {a[6].get('seed', 'unknown')}" for a in have),
             machine=joined(a[6].get("machine") for a in have), sources=sources)
    doc.figure("learning_curves_shipped", "Learning curves of the shipped runs (dashed: the shipped checkpoint).",
               curves_figure(panels), p)
    doc.table("learning_curves", "The learning curves in numbers: the last and the best evaluation of each run, "
              "and the evaluation at the shipped sample count.",
              ["run", "seed", "samples logged", "evaluations", "last evaluation at", "last evaluation return",
               "its std over episodes", "best evaluation at", "best evaluation return", "shipped samples",
               "evaluation return at the shipped samples", "commit"], rows, p)


def section_agents(doc, agents):
    doc.h(2, "2. Expert and IRL agent (stages one and two)", "agents")
    have = [a for a in agents if a[4]]
    if not have:
        doc.p("Not run: no `config/policies/*_eval.yaml`.")
        return
    by_key = {a[0]: a for a in have}
    expert_ret = by_key["expert"][4].get("mean_episodic_return") if "expert" in by_key else None
    rows = []
    for key, label, training, ev, edoc, pv, pdoc, _ in have:
        ret = edoc.get("mean_episodic_return")
        ratio = "1 (reference)" if key == "expert" else (num(ret / expert_ret, 3) if finite(ret) and finite(expert_ret)
                                                          else "n/a")
        paper = PAPER_EPISODIC.get(key)
        paper_ratio = ("1 (reference)" if key == "expert" else
                       num(PAPER_EPISODIC["irl"] / PAPER_EPISODIC["expert"], 3) if key == "irl" else "not in the paper")
        rows.append([label, training, str(pdoc.get("seed", "unknown")), count(pdoc.get("samples")),
                     f"{edoc.get('episodes', '?')} episodes, seed {edoc.get('seed', '?')}"] + eval_cells([edoc])
                    + [ratio, num(paper, 2) if paper else "not in the paper", paper_ratio,
                       f"{PAPER_SAMPLES:,}" if paper else "not in the paper"])
    p = prov(commit=joined(f"{a[1]} {a[6].get('commit', 'unknown')}" for a in have),
             samples=joined(f"{a[1]} {count(a[6].get('samples'))}" for a in have),
             seeds=joined(f"{a[1]} {a[6].get('seed', 'unknown')}" for a in have),
             machine=joined(a[6].get("machine") for a in have),
             sources=[rel(a[3]) for a in have] + [rel(a[5]) for a in have if os.path.isfile(a[5])])
    doc.table("expert_irl", "The agents on the same evaluation episodes (`eval_imitation`), one training seed "
              "each (so no interval over seeds), with the paper's figures beside them (its reward scale differs: "
              "compare the ratios).",
              ["agent", "training", "seed", "samples", "evaluation"] + eval_columns()
              + ["episodic r_I / expert's", "paper: episodic reward", "paper: / expert's", "paper: samples"], rows, p)
    irl = by_key.get("irl")
    rank = load_yaml(os.path.join(ROOT, "config", "rewards", "reward_rank.yaml"))
    if rank:
        rrows = []
        for k in ("expert", "random", "falling"):
            v = rank.get(k)
            if isinstance(v, dict):
                rrows.append([k, num(v.get("mean_r_theta"), 2), num(v.get("mean_r_I"), 4),
                              num(v.get("mean_length"), 1)])
        ipmd = irl[6] if irl else {}
        doc.table("reward_rank", f"The learned reward r_θ ranks the expert first (`rank_reward`, "
                  f"{rank.get('episodes', '?')} episodes each; expert ranked first: "
                  f"{'yes' if rank.get('expert_ranked_first') else 'no'}).",
                  ["policy", "mean r_θ per transition", "mean r_I per step", "mean episode length"], rrows,
                  prov(commit="unknown (reward_rank.yaml does not say)",
                       samples=f"{rank.get('episodes', '?')} episodes per policy; r_θ trained for "
                               f"{count(ipmd.get('samples'))} samples",
                       seeds=f"r_θ from IPMD seed {ipmd.get('seed', 'unknown')}; episode seeds unknown",
                       machine="unknown (reward_rank.yaml does not say)",
                       sources=[rel(os.path.join(ROOT, "config", "rewards", "reward_rank.yaml"))]))


PENDULUM_FILE = os.path.join(ROOT, "docs", "pendulum", "ipmd_pendulum.yaml")


def section_pendulum(doc):
    doc.h(2, "3. IPMD on the pendulum (ground truth)", "pendulum")
    d = (load_yaml(PENDULUM_FILE) or {}).get("ipmd_pendulum_v1")
    if not isinstance(d, dict) or not d.get("settings"):
        doc.p("**Not available from artefacts.** `docs/pendulum/ipmd_pendulum.yaml` is missing or holds no setting; "
              "it is written by `ipmd_pendulum --steps 30000 --out docs/pendulum/ipmd_pendulum.yaml`.")
        return
    doc.p("A task whose true reward is known: a SAC expert's demonstrations, then IPMD trained on r_θ alone "
          f"for {count(d.get('ipmd_steps_per_setting'))} steps per setting. On the same 10 evaluation episodes the "
          f"expert scores {num(d.get('expert_return'), 1)} and a uniformly random policy "
          f"{num(d.get('random_return'), 1)}; {count(d.get('demonstration_transitions'))} demonstration transitions. "
          "\"Of the way\" places the IRL agent's true return (mean of its last three evaluations) between random "
          "(0 %) and the expert (100 %); Pearson is r_θ against the true reward over the expert's and the agent's "
          "state-actions (visited) and over state-actions uniform in the task's box.")
    rows = []
    for st in d["settings"]:
        rows.append([str(st.get("name")), str(st.get("criterion")), f"{st.get('lr_reward'):g}",
                     "yes" if st.get("state_only") else "no", str(st.get("reward_every")),
                     num(st.get("irl_return"), 1), num(100 * st["progress"], 1, " %") if finite(st.get("progress"))
                     else "n/a", num(st.get("pearson_visited"), 3), num(st.get("pearson_box"), 3),
                     num(st.get("wall_seconds"), 0)])
    doc.table("pendulum", "IPMD on the pendulum: the recovered reward against the true one, per setting.",
              ["setting", "criterion", "reward lr", "state-only r_θ", "reward step every", "IRL return (true)",
               "of the way", "Pearson, visited", "Pearson, box", "wall (s)"], rows,
              prov(commit=d.get("commit"),
                   samples=f"{count(d.get('ipmd_steps_per_setting'))} IPMD steps per setting, expert "
                           f"{count(d.get('expert_sac_steps'))} SAC steps",
                   seeds=d.get("seed"), machine=d.get("machine"), sources=[rel(PENDULUM_FILE)]),
              notes=f"Command: `{d.get('command')}`, written {d.get('written')}.")


def analysis_files():
    out = []
    d = os.path.join(ROOT, "docs", "figures", "analysis")
    for path in glob.glob(os.path.join(d, "summary_*_baseline.yaml")):
        b = os.path.basename(path)[len("summary_"):-len("_baseline.yaml")]
        out.append((b, path, os.path.join(d, f"ranking_{b}_baseline.csv")))
    return sorted(out, key=lambda t: pa.order_key(BASELINE_ORDER)(t[0]))


def ranking_of(path):
    rows = read_rows(path) or []
    groups = [r for r in rows if r.get("level") == "group"]
    dims = [r for r in rows if r.get("level") == "dimension"]
    return groups, dims


def fit_row(label, s):
    fit = s.get("fit") or {}
    model = s.get("model") or {}
    att = s.get("attribution") or {}
    comp = (att.get("completeness") or {}).get("relative") or {}

    def pair(d):
        return f"{num(d.get('r2'), 3)} / {num(d.get('rmse'), 2)}" if isinstance(d, dict) else "n/a"
    return [label, count(s.get("samples")), str(s.get("episodes", "unknown")), str(model.get("mixer", "unknown")),
            str(fit.get("epochs", "unknown")), pair(fit.get("train")), pair(fit.get("holdout_random")),
            pair(fit.get("holdout_episodes")), str(att.get("method", "unknown")),
            f"{num(comp.get('median'), 6)} / {num(comp.get('max'), 6)}"]


FIT_HEADER = ["analysis", "samples", "episodes", "mixer", "epochs", "fit R² / RMSE",
              "random-split hold-out R² / RMSE",
              "held-out episodes R² / RMSE", "attribution", "IG completeness, relative: median / max"]


def section_analysis(doc, provs):
    doc.h(2, "4. Reward analysis (VDN/QMIX fit and Integrated Gradients)", "analysis")
    files = [(b, s, r, load_yaml(s)) for b, s, r in analysis_files()]
    files = [f for f in files if f[3]]
    if not files:
        doc.p("Not run: no `docs/figures/analysis/summary_*_baseline.yaml`.")
        return
    reward = localise((files[0][3].get("reward") or {}).get("file"))
    _, ipmd = provenance_of_reward(reward, provs)
    reward_rel = rel(reward) if reward else "unknown"
    reward_doc = None
    if reward:
        rp = reward if os.path.isabs(reward) else os.path.join(ROOT, reward)
        if os.path.isfile(rp):
            with open(rp) as f:
                head = "".join(f.readline() for _ in range(12))
            m = re.search(r"^trained_steps:\s*(\d+)", head, re.M)
            reward_doc = int(m.group(1)) if m else None
    trained = reward_doc if reward_doc is not None else ipmd.get("samples")

    def p_of(items, extra_sources=()):
        return prov(commit=joined(f"{b} baseline {s.get('commit', 'unknown')}" for b, _, _, s in items),
                    samples=joined(f"{count(s.get('samples'))} samples of r_θ ({s.get('episodes', '?')} episodes) "
                                   "per analysis" for _, _, _, s in items)
                    + f"; r_θ (`{reward_rel}`) trained for {count(trained)} samples",
                    seeds=joined(f"fit seed {(s.get('model') or {}).get('seed', 'unknown')}" for _, _, _, s in items)
                    + f"; r_θ from IPMD seed {ipmd.get('seed', 'unknown')}",
                    machine=joined(s.get("machine") for _, _, _, s in items),
                    sources=[rel(x) for _, x, _, _ in items] + list(extra_sources))

    doc.p("The shipped analyses fit the value decomposition to r_θ over the IRL agent's walking and rank the "
          "features by mean |attribution|, once per IG baseline. Each is **one fit of one reward**: the spread "
          "over seeds cannot be computed from the shipped files (one analysis per baseline, one IPMD seed); "
          "`--pipeline` adds it for a pipeline run's seeds. The two baselines are shown side by side.")
    doc.table("analysis_fit", "Fit of the decomposition to r_θ and completeness of the attributions.", FIT_HEADER,
              [fit_row(f"{b} baseline", s) for b, _, _, s in files], p_of(files))
    ranked = [(b, s, rp, ranking_of(rp)) for b, _, rp, s in files if os.path.isfile(rp)]
    if ranked:
        srcs = [rel(rp) for _, _, rp, _ in ranked]

        def ranking_table(what, which, count):
            """rank, then each baseline's name and mean |attribution| of its `which` ranking (0 groups, 1 dimensions)"""
            header = ["rank"]
            for b, _, _, _ in ranked:
                header += [f"{b} baseline: {what}", f"{b} baseline: mean |attr|"]
            rows = []
            for i in range(count):
                row = [str(i + 1)]
                for _, _, _, r in ranked:
                    r = r[which]
                    row += [r[i]["name"], num(float(r[i]["mean_abs"]), 2)] if i < len(r) else ["n/a", "n/a"]
                rows.append(row)
            return header, rows

        header, rows = ranking_table("group", 0, max(len(g) for _, _, _, (g, _) in ranked))
        doc.table("analysis_groups", "Feature groups (the paper's Table I) ranked by mean |attribution|.", header, rows,
                  p_of(files, srcs))
        top = 10
        header, rows = ranking_table("dimension", 1, top)
        doc.table("analysis_dimensions", f"The top {top} feature dimensions.", header, rows, p_of(files, srcs))
        header = ["paper's top four (unordered)", "feature here"]
        for b, _, _, (_, d) in ranked:
            header += [f"{b} baseline: rank of {len(d)}", f"{b} baseline: mean |attr|"]
        rows = []
        for paper_name, ours in PAPER_TOP_FEATURES:
            row = [paper_name, ours]
            for _, _, _, (_, d) in ranked:
                hit = next((x for x in d if x["name"] == ours), None)
                row += [hit["rank"], num(float(hit["mean_abs"]), 2)] if hit else ["not a feature", "n/a"]
            rows.append(row)
        doc.table("analysis_paper", "The paper's four most important features and where they rank here.", header,
                  rows, p_of(files, srcs))
    d = os.path.join(ROOT, "docs", "figures", "analysis")
    for kind, what in (("ranking", "Feature ranking"), ("gait", "Attributions of the top features over the gait")):
        for item in files:
            b = item[0]
            path = os.path.join(d, f"{kind}_{b}_baseline.png")
            if os.path.isfile(path):
                with open(path, "rb") as f:
                    doc.figure(f"analysis_{kind}_{b}", f"{what}, {b} baseline (as shipped by "
                               "`scripts/plot_attribution.py`).", f.read(), p_of([item], [rel(path)]))


def adaptation_plan():
    """[(terrain, reward, seeds)] of studies/adaptation.yaml, or []"""
    plan = load_yaml(os.path.join(ROOT, "studies", "adaptation.yaml")) or {}
    out = []
    for entry in plan.get("runs") or []:
        if isinstance(entry, dict) and "terrain" in entry and "reward" in entry:
            for s in entry.get("seeds") or []:
                out.append((str(entry["terrain"]), str(entry["reward"]), int(s)))
    return out


def run_commit(run):
    return (load_yaml(os.path.join(run.path, "provenance.yaml")) or {}).get("commit")


def run_machine(run):
    return (load_yaml(os.path.join(run.path, "provenance.yaml")) or {}).get("machine")


def study_figures(runs, zero_shots):
    """[(file name, PNG bytes or the 'skipped' reason)] from plot_adaptation's figure functions"""
    tmp = tempfile.mkdtemp(prefix="make_report_adaptation_")
    out = []
    try:
        for name, make in pa.figure_makers(runs, zero_shots, tmp):
            result = make()
            if result.startswith("skipped"):
                out.append((name, result))
            else:
                with open(result, "rb") as f:
                    out.append((name, f.read()))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out


FIGURE_TITLE = {
    "speed_table.png": "Mean sagittal CoM speed per terrain and reward on held-out maps (bars: mean over seeds ± "
                       "95 % t interval; dots: seeds; diamonds: the paper's single runs).",
    "travel_distance.png": "Sagittal travel over time of the first held-out episode.",
    "lateral.png": "CoM path in the ground plane and lateral-velocity spread per reward.",
    "grf.png": "Vertical ground reaction forces, first 4 s of the first held-out episode (shaded: flight).",
    "learning_curves.png": "Learning curves of the adaptation runs (training return of each run's own reward).",
}


def section_adaptation(doc, study, zero_paths, tag, plan=None, only=None):
    """the adaptation tables and figures of one study folder; tag makes the ids unique; only: the run folder
    names to keep (None: every run)"""
    try:
        runs = pa.find_runs(study)
    except SystemExit:
        doc.p(f"Not run: `{rel(study)}` holds no adaptation runs.")
        return []
    if only:
        kept = [r for r in runs if r.name in only]
        unknown = sorted(set(only) - {r.name for r in runs})
        if unknown:
            doc.p(f"Runs the manifest lists that `{rel(study)}` does not hold: {', '.join(unknown)}.")
        if not kept:
            doc.p(f"Not run: none of the manifest's runs is in `{rel(study)}`.")
            return []
        runs = kept
    zero_shots = pa.load_zero_shot(zero_paths) if zero_paths else []
    evaluated = [r for r in runs if r.evaluation is not None]
    style_terms = {}
    for r in runs:
        style_terms.setdefault(r.reward, reward_text(r.info.get("reward_terms")) or r.reward)
    commits = joined(run_commit(r) for r in sorted(runs, key=lambda r: r.name))
    samples = joined(count(r.samples()) for r in runs)
    seeds = joined(str(s) for s in sorted({r.seed for r in runs}))
    machine = joined(run_machine(r) for r in sorted(runs, key=lambda r: r.name))
    sources = [rel(study) + "/*/{run,evaluation,eval_sine,provenance}.yaml, metrics.csv, trace*.csv"]

    def p_of(extra=(), zs=False):
        c = commits
        if zs and zero_shots:
            c += "; zero-shot evaluations " + joined(z.doc.get("commit") for z in zero_shots)
        return prov(commit=c, samples=f"{samples} samples per run (the paper: {PAPER_SAMPLES:,})", seeds=seeds,
                    machine=machine + ("; zero-shot: unknown (their files do not say)" if zs and zero_shots else ""),
                    sources=sources + list(extra))

    # the paper's comparison
    rows = []
    for t in ["random", "gradual", "gravel"]:
        ours = {}
        for w in ("hand", "hand_learned"):
            vals = [v for _, v in pa.seed_values(pa.cell(evaluated, t, w), "mean_speed")]
            ours[w] = vals
        base, adapt = pa.PAPER_SPEED["hand"][t], pa.PAPER_SPEED["hand_learned"][t]

        def cell_of(vals):
            return f"{pm(vals, 3)} ({len(vals)} seed{'s' * (len(vals) != 1)})" if vals else "not run"
        mb = pa.interval(ours["hand"])[0]
        ml = pa.interval(ours["hand_learned"])[0]
        ratio = num(ml / mb, 2) if ours["hand"] and ours["hand_learned"] and mb else "n/a (not run)"
        rows.append([PAPER_TERRAIN_NAME[t], num(base, 4), num(adapt, 4), num(adapt / base, 2),
                     cell_of(ours["hand"]), cell_of(ours["hand_learned"]), ratio])
    zs_paths = [rel(z.path) for z in zero_shots]
    doc.table(f"{tag}_paper", "Mean sagittal CoM speed (m/s) with the hand-made reward r_h and the adaptive reward "
              "r_h + r_θ: the paper's single runs beside this study (mean ± 95 % t interval over seeds).",
              ["terrain", "paper: r_h", "paper: r_h + r_θ", "paper: ratio", "here: r_h", "here: r_h + 0.02 r_θ",
               "here: ratio"], rows, p_of())
    # the study table
    extras = sorted({x for r in runs for x in r.extra})
    header = (["terrain", "reward", "seeds", "samples", "falls", "mean speed (m/s)", "steps walked",
               "speed walking (m/s)", "travel (m)", "lateral-velocity std (m/s)", "flight fraction"]
              + [h for x in extras for h in (f"{x} zero-shot: falls", f"{x} zero-shot: mean speed (m/s)")]
              + ["paper: mean speed (m/s)"])
    rows = []
    for t in pa.sort_terrains(r.terrain for r in runs):
        for w in pa.sort_rewards(r.reward for r in runs if r.terrain == t):
            rs = [r for r in pa.cell(runs, t, w) if r.evaluation is not None]
            if not rs:
                continue
            row = [t, f"{w} ({style_terms[w]})", f"{len(rs)} ({', '.join(str(r.seed) for r in rs)})",
                   joined(count(r.samples()) for r in rs), pa.falls_text([r.evaluation for r in rs])]
            for key, digits in (("mean_speed", 3), ("length", 1), ("mean_speed_walking", 3), ("travel", 2),
                                ("lateral_velocity_std", 3), ("flight_fraction", 3)):
                row.append(pm([v for _, v in pa.seed_values(rs, key)], digits))
            for x in extras:
                xs = [r for r in rs if x in r.extra]
                row += [pa.falls_text([r.extra[x] for r in xs]) if xs else "not run",
                        pm([v for _, v in pa.seed_values(xs, "mean_speed", lambda r: r.extra[x])], 3)]
            paper = pa.PAPER_SPEED.get(w, {}).get(t)
            row.append(num(paper, 4) if paper is not None else "not in the paper")
            rows.append(row)
    doc.table(f"{tag}_study", "The study: each seed's value is its mean over its held-out maps; cells are the mean "
              "over seeds ± the 95 % t interval (one seed: its value alone); falls summed over seeds.",
              header, rows, p_of())
    # per seed
    rows = []
    for r in sorted(evaluated, key=lambda r: (pa.order_key(pa.TERRAIN_ORDER)(r.terrain),
                                              pa.order_key(pa.REWARD_ORDER)(r.reward), r.seed)):
        e = r.evaluation
        rows.append([r.terrain, r.reward, str(r.seed), count(r.samples()), f"{e.falls}/{e.episodes}",
                     num(e.mean("mean_speed"), 3), num(e.ci("mean_speed"), 3), num(e.mean("length"), 1),
                     str(run_commit(r) or "unknown"), str(e.doc.get("commit", "unknown")),
                     str(run_machine(r) or "unknown")])
    doc.table(f"{tag}_seeds", "Every run (seed) of the study on its held-out maps (± : 95 % t interval over the "
              "maps of that run).", ["terrain", "reward", "seed", "samples", "falls", "mean speed (m/s)",
                                     "± over maps", "steps walked", "training commit", "evaluation commit",
                                     "machine"], rows, p_of())
    if zero_shots:
        rows = []
        for z in sorted(zero_shots, key=lambda z: (pa.order_key(pa.TERRAIN_ORDER)(z.terrain), z.policy_name())):
            rows.append([z.terrain, z.policy_name(), pa.falls_text([z])]
                        + [pa.fmt_pm(z.mean(k), z.ci(k), d) for k, d in
                           (("mean_speed", 3), ("mean_speed_walking", 3), ("travel", 2),
                            ("lateral_velocity_std", 3), ("flight_fraction", 3))]
                        + [str(z.doc.get("commit", "unknown"))])
        doc.table(f"{tag}_zero_shot", "The flat-ground policies zero-shot on the terrains (one policy each: ± is the "
                  "95 % t interval over its episodes).",
                  ["terrain", "policy", "falls", "mean speed (m/s)", "speed walking (m/s)", "travel (m)",
                   "lateral-velocity std (m/s)", "flight fraction", "commit"], rows,
                  prov(commit=joined(z.doc.get("commit") for z in zero_shots),
                       samples=zero_shot_budget(zero_shots),
                       seeds="episode seeds " + joined(z.doc.get("seed") for z in zero_shots),
                       machine="unknown (the zero-shot files do not say)", sources=zs_paths))
    if plan:
        present = {(r.terrain, r.reward, r.seed) for r in evaluated}
        groups = {}
        for t, w, s in plan:
            groups.setdefault((t, w), []).append(s)
        rows = []
        for (t, w), ss in groups.items():
            done = [s for s in ss if (t, w, s) in present]
            missing = [s for s in ss if (t, w, s) not in present]
            rows.append([t, w, ", ".join(map(str, ss)), ", ".join(map(str, done)) or "none",
                         ", ".join(map(str, missing)) or "none"])
        doc.table(f"{tag}_plan", "The study's plan (`studies/adaptation.yaml`) against the runs with artefacts.",
                  ["terrain", "reward", "seeds planned", "seeds evaluated", "seeds without artefacts"], rows,
                  p_of(["studies/adaptation.yaml"]))
    for name, data in study_figures(runs, zero_shots):
        title = FIGURE_TITLE.get(name)
        if title is None and name.startswith("zero_shot_"):
            title = f"Zero-shot on {name[len('zero_shot_'):-4]}: falls and speed of the policies trained elsewhere."
        if isinstance(data, str):
            doc.p(f"{title or name} Not drawn: {data[len('skipped: '):]}.")
        else:
            doc.figure(f"{tag}_{name[:-4]}", title or name, data, p_of([], zs=name in ("speed_table.png",)
                                                                        or name.startswith("zero_shot_")))
    return runs


def zero_shot_budget(zero_shots):
    provs = provenance_files()
    parts = []
    for z in sorted(zero_shots, key=lambda z: z.policy_name()):
        _, pd = provenance_of_policy(z.doc.get("policy"), provs)
        parts.append(f"{z.policy_name()} trained for {count(pd.get('samples'))} samples")
    episodes = joined(z.episodes for z in zero_shots)
    return joined(parts) + f"; {episodes} episodes per terrain"


def section_robustness(doc, provs):
    doc.h(2, "6. Robustness envelopes", "robustness")
    paths = glob.glob(os.path.join(ROOT, "docs", "robustness", "*", "robustness.yaml"))
    order = list(ROBUSTNESS_LABEL)
    paths = sorted(paths, key=lambda p: pa.order_key(order)(os.path.basename(os.path.dirname(p))))
    data, labels = [], []
    for p in paths:
        d = load_yaml(p)
        if d and "sweeps" in d:
            data.append(d)
            key = os.path.basename(os.path.dirname(p))
            labels.append(ROBUSTNESS_LABEL.get(key, key))
    if not data:
        doc.p("Not run: no `docs/robustness/*/robustness.yaml`.")
        return
    train = []
    for d, label in zip(data, labels):
        _, pd = provenance_of_policy(d.get("policy"), provs)
        train.append((label, pd))

    def episodes(d):
        return sum(int(lv.get("episodes", 0)) for s in d["sweeps"] for lv in s["levels"])
    p = prov(commit=joined(f"{lb} {d.get('commit', 'unknown')}" for d, lb in zip(data, labels)),
             samples=joined(f"{lb} {episodes(d):,} evaluation episodes ({d.get('episodes_per_level')} per level), "
                            f"policy trained for {count(pd.get('samples'))} samples"
                            for (lb, pd), d in zip(train, data)),
             seeds=joined(f"{lb}: episode seed {d.get('seed', 'unknown')}, training seed {pd.get('seed', 'unknown')}"
                          for (lb, pd), d in zip(train, data)),
             machine=joined(d.get("machine") for d in data), sources=[rel(x) for x in paths])
    tmp = tempfile.mkdtemp(prefix="make_report_robustness_")
    try:
        out = os.path.join(tmp, "robustness.png")
        pr.figure(data, labels, out)
        with open(out, "rb") as f:
            png = f.read()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    doc.figure("robustness", "Fall rate per perturbation level (`scripts/plot_robustness.py`; hatched: no fall but "
               "below the r_I bar; right of each row: the fall-free envelope).", png, p)
    aims = {}
    for d in data:
        for a in d.get("aim") or []:
            aims.setdefault(a["sweep"], f"{pr.fmt(a['lo'])}–{pr.fmt(a['hi'])}")
    rows = []
    for s in data[0]["sweeps"]:
        row = [f"{s['name']} ({s['unit']})" if s.get("unit") else s["name"]]
        for d in data:
            x = next((y for y in d["sweeps"] if y["name"] == s["name"]), None)
            row.append("not swept" if x is None else pr.envelope_cell(x).strip())
        row.append(aims.get(s["name"], "none set"))
        rows.append(row)
    doc.table("robustness_envelopes", "The envelope of each sweep: the widest fall-free range of levels around the "
              "nominal one.", ["sweep"] + labels + ["aim"], rows, p)
    rows = []
    for sweep in aims:
        row = [sweep, aims[sweep]]
        for d in data:
            a = next((x for x in d.get("aim") or [] if x["sweep"] == sweep), None)
            row.append("n/a" if a is None else f"{'met' if a['met'] else 'missed'} ({a['falls']} falls)")
        rows.append(row)
    rows.append(["all", "—"] + [("met" if d.get("aim_met") else "missed") if "aim_met" in d else "n/a" for d in data])
    doc.table("robustness_aim", "The plan's aim: no fall over each range.", ["sweep", "range"] + labels, rows, p)


def section_cost(doc, agents, pipeline_manifest=None):
    doc.h(2, "7. Benchmarks, cost and timing", "benchmarks")
    bench = sorted(glob.glob(os.path.join(ROOT, "docs", "bench", "*.yaml")))
    if bench:
        doc.p("Each table is one benchmark run, written by the bench itself (`--out FILE.yaml`, "
              "`bench/bench_record.h`; `scripts/record_benchmarks.sh` runs them all). The load average before and "
              "after says whether anything else ran beside it.")
        for path in bench:
            d = (load_yaml(path) or {}).get("bench_record_v1")
            name = os.path.basename(path)[:-5]
            if not isinstance(d, dict) or not isinstance(d.get("figures"), dict):
                doc.p(f"`{rel(path)}`: not a bench_record_v1 file; not shown.")
                continue
            units = d.get("units") or {}
            rows = [[k, bench_value(v), str(units.get(k, ""))] for k, v in d["figures"].items()]
            notes = " ".join([f"Command: `{d.get('command')}`, {d.get('date')}; load average {d.get('load_before')} "
                              f"before, {d.get('load_after')} after."]
                             + [f"{k}: {v}." for k, v in (d.get("notes") or {}).items()])
            doc.table(f"bench_{name}", f"Benchmark `{d.get('bench')}` ({name}).", ["figure", "value", "unit"], rows,
                      prov(commit=d.get("commit"), samples="n/a (a benchmark)", seeds="n/a", machine=d.get("machine"),
                           sources=[rel(path)]), notes=notes)
    else:
        doc.p("**No benchmark result is recorded in an artefact file.** Run `scripts/record_benchmarks.sh` (each "
              "bench with `--out docs/bench/NAME.yaml`) and commit `docs/bench/`.")
    rows = []
    for key, label, _, _, _, pv, pdoc, _ in agents:
        if pdoc:
            rows.append(cost_row(label, pdoc, rel(pv)))
    for r in sorted(glob.glob(os.path.join(ROOT, "studies", "adaptation", "*", "provenance.yaml"))):
        d = load_yaml(r)
        if d:
            rows.append(cost_row(f"adaptation {os.path.basename(os.path.dirname(r))}", d, rel(r),
                                 wall=d.get("wall_seconds_total")))
    for r in sorted(glob.glob(os.path.join(ROOT, "docs", "robustness", "*", "robustness.yaml"))):
        d = load_yaml(r)
        if d:
            n = sum(int(lv.get("episodes", 0)) for s in d.get("sweeps", []) for lv in s["levels"])
            w = d.get("wall_seconds")
            rows.append([f"robustness sweep {os.path.basename(os.path.dirname(r))}", f"{n:,} episodes",
                         "n/a", num(w, 1), (f"{num(n / w, 3)} episodes/s" if finite(w) and w else "n/a")
                         + (f", {d['threads']} thread(s)" if "threads" in d else ""), str(d.get("commit", "unknown")),
                         str(d.get("machine", "unknown")), rel(r)])
    if rows:
        doc.table("cost", "Cost of the shipped runs as their files record it (wall time on a shared machine: "
                  "throughputs vary run to run).",
                  ["run", "samples", "updates", "wall time (s)", "throughput", "commit", "machine",
                   "file"], rows,
                  prov(commit="per row", samples="per row", seeds="n/a (cost, not a result)", machine="per row",
                       sources=["config/policies/*_provenance.yaml", "studies/adaptation/*/provenance.yaml",
                                "docs/robustness/*/robustness.yaml"]))
    for path in sorted(glob.glob(os.path.join(ROOT, "docs", "soak", "summary_*.yaml"))):
        d = load_yaml(path)
        if not d:
            continue
        sp = prov(commit=d.get("commit", "unknown (the soak summary does not say)"),
                  samples=f"{num(d.get('seconds'), 0)} s of the realtime graph, {d.get('samples', '?')} samples of "
                          f"{d.get('period_s', '?')} s", seeds="n/a",
                  machine=d.get("machine", "unknown (the soak summary does not say)"), sources=[rel(path)])
        rows = [[name, count(s.get("messages")), num(s.get("mean_hz"), 3), num(s.get("min_hz"), 3),
                 num(s.get("max_hz"), 3)] for name, s in (d.get("streams") or {}).items()]
        doc.table(f"soak_streams_{os.path.basename(path)[8:-5]}", f"Soak of the realtime graph: message streams "
                  f"(nominal state rate {num(d.get('nominal_state_hz'), 3)} Hz).",
                  ["stream", "messages", "mean rate (Hz)", "min (Hz)", "max (Hz)"], rows, sp)
        rows = [[name, num(n.get("rss_warm_mb"), 2), num(n.get("rss_end_mb"), 2), num(n.get("growth_mb"), 2),
                 num(n.get("growth_mb_per_h"), 2), num(n.get("cpu_mean_pct"), 1)]
                for name, n in (d.get("nodes") or {}).items() if isinstance(n, dict)]
        doc.table(f"soak_nodes_{os.path.basename(path)[8:-5]}", "Soak: memory and CPU per node after the warm-up.",
                  ["node", "RSS warm (MB)", "RSS end (MB)", "growth (MB)", "growth (MB/h)", "mean CPU (%)"], rows, sp)
        rows = [[k, num(v, 1) if isinstance(v, float) else str(v)] for k, v in (d.get("sim_bridge") or {}).items()]
        doc.table(f"soak_bridge_{os.path.basename(path)[8:-5]}", "Soak: sim_bridge's counters and timing.",
                  ["figure", "value"], rows, sp)
        if isinstance(d.get("bag_check"), dict):
            rows = [[k, num(v, 3) if isinstance(v, float) else str(v)] for k, v in d["bag_check"].items()
                    if not isinstance(v, list)]
            doc.table(f"soak_bag_check_{os.path.basename(path)[8:-5]}", "Soak: the unanswered states counted again "
                      "from the bag (`scripts/soak_bag_check.py`; latencies as the recorder received them).",
                      ["figure", "value"], rows, sp)
        png = path.replace("summary_", "soak_").replace(".yaml", ".png")
        sp = dict(sp, sources=sp["sources"] + [rel(png)])
        if os.path.isfile(png):
            with open(png, "rb") as f:
                doc.figure(f"soak_{os.path.basename(path)[8:-5]}", "Soak of the realtime graph over time (as "
                           "shipped by `scripts/soak_monitor.py`).", f.read(), sp)


def cost_row(label, d, source, wall=None):
    s, w = d.get("samples"), wall if wall is not None else d.get("wall_seconds")
    return [label, count(s), count(d.get("updates")), num(w, 1),
            f"{num(s / w, 1)} samples/s" if finite(s) and finite(w) and w else "n/a",
            str(d.get("commit", "unknown")), str(d.get("machine", "unknown")), source]


def bench_value(v):
    """a benchmark figure as printed: four significant digits, integers as they are"""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return str(v)
    if not finite(v):
        return "n/a"
    if float(v).is_integer() and abs(v) < 1e15:
        return f"{int(v)}"
    return f"{v:.4g}"


def flatten(d, prefix=""):
    out = []
    if isinstance(d, dict):
        for k, v in d.items():
            out += flatten(v, f"{prefix}{k}.")
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out += flatten(v, f"{prefix}{i}.")
    else:
        v = d
        if isinstance(v, float):
            v = f"{v:.6g}"
        out.append((prefix[:-1], "null" if v is None else str(v)))
    return out


# ---------------------------------------------------------------------------------------------------
# a pipeline run (scripts/reproduce.py's manifest)

class Pipeline:
    def __init__(self, run_dir):
        self.dir = os.path.abspath(run_dir)
        self.manifest_path = os.path.join(self.dir, "manifest.yaml")
        self.doc = load_yaml(self.manifest_path)
        if self.doc is None:
            sys.exit(f"make_report: {self.manifest_path} is missing or not a YAML mapping "
                     "(pass the folder scripts/reproduce.py wrote)")
        self.info = self.doc.get("pipeline") if isinstance(self.doc.get("pipeline"), dict) else {}
        self.stages = self.doc.get("stages") if isinstance(self.doc.get("stages"), dict) else {}

    def path(self, p):
        """a manifest path: absolute, else relative to the run folder, else to the repository root"""
        if not p:
            return None
        p = str(p)
        if os.path.isabs(p):
            return p
        for base in (self.dir, ROOT):
            if os.path.exists(os.path.join(base, p)):
                return os.path.join(base, p)
        return os.path.join(self.dir, p)

    def stage(self, name):
        s = self.stages.get(name)
        return s if isinstance(s, dict) else None

    def seeds(self, name):
        s = self.stage(name) or {}
        seeds = s.get("seeds") if isinstance(s.get("seeds"), dict) else {}
        return [(str(k), seeds[k] if isinstance(seeds[k], dict) else {}) for k in seed_sort(seeds)]

    def prov(self, stages=(), sources=()):
        """the provenance of a table or figure of the stages named (a name or a list)"""
        stages = [stages] if isinstance(stages, str) else list(stages)
        samples, seeds = [], []
        for st in stages:
            s = self.stage(st) or {}
            samples.append(f"{st} {count(s['samples'])} samples per seed" if finite(s.get("samples"))
                           else f"{st} {'unknown' if st in self.stages else 'not run'}")
            ks = [k for k, _ in self.seeds(st)]
            seeds.append(f"{st} {', '.join(ks) if ks else ('unknown' if st in self.stages else 'not run')}")
        if not stages:
            samples = [f"preset {self.info.get('preset', 'unknown')}; per stage in the table"]
            seeds = ["per stage in the table"]
        return prov(commit=self.info.get("commit"), samples="; ".join(samples), seeds="; ".join(seeds),
                    machine=self.info.get("machine"), sources=[rel(self.manifest_path)] + list(sources))

    def show(self, p):
        return rel(p) if p else "none"


def section_pipeline(doc, run):
    info = run.info
    doc.h(2, "8. Pipeline run", "pipeline")
    doc.p(f"From `{rel(run.manifest_path)}` (`scripts/reproduce.py`): preset `{info.get('preset', 'unknown')}`, "
          f"commit {info.get('commit', 'unknown')}, started {info.get('started', 'unknown')}, machine "
          f"{info.get('machine', 'unknown')}.")
    rows = []
    for name in ("expert", "ipmd", "irl_eval", "analysis", "adaptation"):
        s = run.stage(name)
        seeds = [k for k, _ in run.seeds(name)]
        rows.append([name, "run" if s is not None else "not run",
                     num(s.get("wall_seconds"), 1) if s and finite(s.get("wall_seconds")) else "n/a",
                     count(s.get("samples")) if s and finite(s.get("samples")) else "n/a",
                     ", ".join(seeds) if seeds else "n/a"])
    doc.table("pipeline_stages", "The stages of the run.", ["stage", "status", "wall time (s)", "samples per seed",
                                                            "seeds"], rows, run.prov())
    # learning curves
    doc.h(3, "8.1 Learning curves of every seed", "pipeline-curves")
    panels, rows, srcs = [], [], []
    for name, label in (("expert", "expert (SAC on r_I)"), ("ipmd", "IRL agent (IPMD on r_θ)")):
        seeds = run.seeds(name)
        if not seeds:
            continue
        curves = [(k, Curve(run.path(v.get("metrics")))) for k, v in seeds]
        panels.append((f"{label}: {len(curves)} seed{'s' * (len(curves) != 1)}", curves, None))
        lasts = []
        for k, c in curves:
            srcs.append(run.show(c.path))
            if c.cols is None:
                rows.append([name, k, "missing", "n/a", "n/a", "n/a", "n/a"])
                continue
            s = c.summary()
            last, best = s.get("last_eval"), s.get("best_eval")
            if last:
                lasts.append(last[1])
            rows.append([name, k, count(s["last_step"]), str(s["evaluations"]),
                         num(last[1], 2) if last else "n/a", count(best[0]) if best else "n/a",
                         num(best[1], 2) if best else "n/a"])
        rows.append([name, "mean ± 95 % t", "—", "—", pm(lasts, 2), "—", "—"])
    if panels:
        doc.figure("pipeline_learning_curves", "Evaluation return of every seed, their mean and the 95 % t band "
                   "over seeds (on the steps every seed evaluated).", curves_figure(panels),
                   run.prov(["expert", "ipmd"], srcs))
        doc.table("pipeline_curves", "The learning curves in numbers, per seed.",
                  ["stage", "seed", "samples logged", "evaluations", "last evaluation return", "best evaluation at",
                   "best evaluation return"], rows, run.prov(["expert", "ipmd"], srcs))
    else:
        doc.p("Not run: neither the expert nor the IPMD stage is in the manifest.")
    # agents
    doc.h(3, "8.2 Expert and IRL agent over seeds", "pipeline-agents")
    rows, srcs = [], []
    per_seed = {}
    for name, label in (("expert", "expert"), ("ipmd", "IRL agent")):
        seeds = run.seeds(name)
        if not seeds:
            rows.append([label, "not run" if run.stage(name) is None else "no seeds in the manifest"]
                        + ["n/a"] * 5 + ["n/a"])
            continue
        docs = []
        for k, v in seeds:
            p = run.path(v.get("eval"))
            d = load_yaml(p)
            srcs.append(run.show(p))
            docs.append(d)
            per_seed.setdefault(name, {})[k] = d
            paper = PAPER_EPISODIC["expert" if name == "expert" else "irl"]
            rows.append([label, k] + eval_cells([d]) + [num(paper, 2)])
        rows.append([label, f"mean ± 95 % t over {len([d for d in docs if d])} seeds"] + eval_cells(docs)
                    + [num(PAPER_EPISODIC["expert" if name == "expert" else "irl"], 2)])
    doc.table("pipeline_agents", "The agents per seed and over seeds, with the paper's episodic reward beside.",
              ["agent", "seed"] + eval_columns() + ["paper: episodic reward"], rows,
              run.prov(["expert", "ipmd"], srcs))
    ratio = ((run.stage("irl_eval") or {}).get("ratio") or {})
    if run.stage("irl_eval") is None:
        doc.p("IRL / expert ratio: not run (no `irl_eval` stage).")
    else:
        rows = []
        per = ratio.get("per_seed") if isinstance(ratio.get("per_seed"), dict) else {}
        computed = []
        for k in seed_sort(per):
            e = (per_seed.get("expert") or {}).get(k)
            i = (per_seed.get("ipmd") or {}).get(k)
            c = (i["mean_episodic_return"] / e["mean_episodic_return"]) if e and i else None
            if c is not None:
                computed.append(c)
            rows.append([k, num(per[k], 3), num(c, 3) if c is not None else "n/a (no eval files)",
                         num(PAPER_EPISODIC["irl"] / PAPER_EPISODIC["expert"], 3)])
        rows.append(["mean ± 95 % (manifest)", f"{num(ratio.get('mean'), 3)} ± {num(ratio.get('ci95'), 3)}",
                     pm(computed, 3) if computed else "n/a",
                     num(PAPER_EPISODIC["irl"] / PAPER_EPISODIC["expert"], 3)])
        doc.table("pipeline_ratio", "IRL agent's episodic r_I / the expert's, per seed (as the manifest states it, and "
                  "recomputed from the seeds' evaluation files), with the paper's 482.87 / 447.2.",
                  ["seed", "ratio (manifest)", "ratio from the eval files", "paper"], rows,
                  run.prov(["expert", "ipmd", "irl_eval"]))
    # analysis
    doc.h(3, "8.3 Reward analysis over seeds", "pipeline-analysis")
    seeds = run.seeds("analysis")
    if not seeds:
        doc.p("Not run: no `analysis` stage (or no seeds in it).")
    else:
        rankings, summaries, srcs = {}, {}, []
        for k, v in seeds:
            d = run.path(v.get("dir"))
            rp = run.path(v.get("ranking")) or (os.path.join(d, "ranking.csv") if d else None)
            if rp and os.path.isfile(rp):
                rankings[k] = ranking_of(rp)
                srcs.append(run.show(rp))
            if d and os.path.isfile(os.path.join(d, "summary.yaml")):
                summaries[k] = load_yaml(os.path.join(d, "summary.yaml"))
                srcs.append(run.show(os.path.join(d, "summary.yaml")))
        ap = run.prov("analysis", srcs)
        lacking = [k for k, _ in seeds if k not in rankings and k not in summaries]
        if lacking:
            doc.p(f"Analysis seeds without a ranking.csv or summary.yaml: {', '.join(lacking)}.")
        ipmd = run.stage("ipmd") or {}
        ap["samples"] = (joined(f"{count(x.get('samples'))} samples of r_θ per seed" for x in summaries.values() if x)
                         + " (summary.yaml); r_θ trained for "
                         + (f"{count(ipmd['samples'])} samples per seed (ipmd stage)" if finite(ipmd.get("samples"))
                            else "unknown samples"))
        ap["commit"] = f"{run.info.get('commit', 'unknown')} (pipeline); analyses " + joined(
            x.get("commit") for x in summaries.values() if x)
        if summaries:
            doc.table("pipeline_analysis_fit", "Fit and completeness per seed.", FIT_HEADER,
                      [fit_row(f"seed {k}", s) for k, s in summaries.items() if s], ap)
        if rankings:
            names = []
            for g, _ in rankings.values():
                names += [r["name"] for r in g if r["name"] not in names]
            rows = []
            stats = []
            for nm in names:
                ranks, vals = [], []
                for k in rankings:
                    hit = next((r for r in rankings[k][0] if r["name"] == nm), None)
                    ranks.append(int(hit["rank"]) if hit else None)
                    vals.append(float(hit["mean_abs"]) if hit else float("nan"))
                stats.append((nm, ranks, vals))
            stats.sort(key=lambda t: (-pa.interval(t[2])[0] if finite(pa.interval(t[2])[0]) else 0, t[0]))
            for nm, ranks, vals in stats:
                rk = [r for r in ranks if r is not None]
                rows.append([nm] + [str(r) if r is not None else "n/a" for r in ranks]
                            + [f"{min(rk)}–{max(rk)}" if rk else "n/a", pm(vals, 2)])
            doc.table("pipeline_analysis_groups", "Feature groups: rank per seed, the range of ranks, and the mean "
                      "|attribution| over seeds ± 95 % t.",
                      ["group"] + [f"rank, seed {k}" for k in rankings] + ["rank range", "mean |attr|"], rows, ap)
            fig, ax = plt.subplots(figsize=(8, 0.35 * len(stats) + 1.4))
            y = np.arange(len(stats))
            for j, (nm, _, vals) in enumerate(stats):
                mean, half, n = pa.interval(vals)
                ax.barh(j, mean, xerr=half if n > 1 else None, color="C0", alpha=0.6, capsize=3)
                ax.scatter([v for v in vals if finite(v)], [j] * sum(1 for v in vals if finite(v)), color="k", s=10,
                           zorder=3)
            ax.set_yticks(y)
            ax.set_yticklabels([s[0] for s in stats], fontsize=8)
            ax.invert_yaxis()
            ax.set_xlabel("mean |attribution|")
            ax.set_title(f"Feature groups over {len(rankings)} seeds (bar: mean ± 95 % t; dots: seeds)", fontsize=10)
            ax.grid(axis="x", alpha=0.3)
            fig.tight_layout()
            doc.figure("pipeline_analysis_groups", "Feature-group attributions over the seeds.", png_bytes(fig), ap)
        rc = run.path((run.stage("analysis") or {}).get("rank_correlation"))
        rcd = load_yaml(rc)
        if rcd:
            doc.table("pipeline_rank_correlation",
                      "Rank correlation of the seeds' rankings (as the pipeline wrote it).",
                      ["key", "value"], [[k, v] for k, v in flatten(rcd)],
                      dict(ap, sources=[rel(run.manifest_path), run.show(rc)]))
        else:
            doc.p(f"Rank correlation: {'missing (' + run.show(rc) + ')' if rc else 'not in the manifest'}.")
    # adaptation
    doc.h(3, "8.4 Adaptation", "pipeline-adaptation")
    ad = run.stage("adaptation")
    d = run.path(ad.get("dir")) if ad else None
    if not d or not os.path.isdir(d):
        doc.p(f"Not run: the adaptation folder {run.show(d)} is missing." if d else "Not run: no `adaptation` stage.")
    else:
        names, parents = [], set()
        for r in ad.get("runs") or []:
            if isinstance(r, dict):
                if r.get("dir"):  # the run folders' own parent (reproduce.py: <dir>/artefacts/<run>)
                    parents.add(os.path.dirname(os.path.normpath(run.path(r["dir"]))))
                r = r.get("name") or r.get("run") or r.get("dir") or r.get("run_dir")
            if r:
                names.append(os.path.basename(os.path.normpath(str(r))))
        if len(parents) == 1 and os.path.isdir(next(iter(parents))):
            d = next(iter(parents))
        doc.p(f"From `{run.show(d)}` ({len(names)} runs listed in the manifest"
              + ("; every run folder there is shown)." if not names else ")."))
        section_adaptation(doc, d, [], "pipeline_adaptation", only=names or None)


# ---------------------------------------------------------------------------------------------------

def gaps(args, agents):
    items = []
    if not os.path.isfile(PENDULUM_FILE):
        items.append("**IPMD on the pendulum**: `docs/pendulum/ipmd_pendulum.yaml` is missing. To fill: "
                     "`ipmd_pendulum --steps 30000 --out docs/pendulum/ipmd_pendulum.yaml`.")
    if not glob.glob(os.path.join(ROOT, "docs", "bench", "*.yaml")):
        items.append("**Benchmarks**: no file under `docs/bench/`. To fill: `scripts/record_benchmarks.sh`.")
    single = [a[1] for a in agents if a[6] and not isinstance(a[6].get("seed"), list)]
    if single:
        items.append(f"**Seeds of stages one and two**: the shipped {', '.join(single)} are one training seed each, "
                     "so their table has no interval over seeds. To fill: a pipeline run with several seeds "
                     "(`scripts/reproduce.py`, then `--pipeline`).")
    items.append("**Spread of the reward analysis over seeds**: one fit of one reward per baseline is shipped. To "
                 "fill: the pipeline's analysis stage over several IPMD seeds (`--pipeline`).")
    plan = adaptation_plan()
    if plan:
        present = {(str(r.get("terrain")), str(r.get("reward")), int(r.get("seed")))
                   for r in (load_yaml(p) for p in glob.glob(os.path.join(ROOT, "studies", "adaptation", "*",
                                                                           "run.yaml")))
                   if r and finite(r.get("seed"))}
        done_eval = {t for t in present if os.path.isfile(os.path.join(
            ROOT, "studies", "adaptation", f"{t[0]}-{t[1]}-s{t[2]}", "evaluation.yaml"))}
        missing = [f"{t}-{w}-s{s}" for t, w, s in plan if (t, w, s) not in done_eval]
        if missing:
            items.append(f"**Adaptation runs**: {len(missing)} of the {len(plan)} runs of `studies/adaptation.yaml` "
                         f"have no artefacts ({', '.join(missing)}); the paper's random and gradual terrains have "
                         "no r_h / r_h + r_θ comparison where those are missing. To fill: `scripts/run_study.py "
                         "studies/adaptation.yaml` (it resumes), then regenerate.")
    items.append("**Provenance the files do not carry**: `config/rewards/reward_rank.yaml`, `studies/zero_shot/*.yaml` "
                 "(machine) and `docs/soak/summary_*.yaml` (commit, machine) do not record it; their captions say "
                 "'unknown'. To fill: write commit and machine into those files where they are made.")
    for path in sorted(PROBLEMS):
        items.append(f"**`{path}`** is {PROBLEMS[path]}. To fill: fix the file (quote the value) where it is made.")
    if args.pipeline is None:
        items.append("**Pipeline run**: none given (`--pipeline DIR`).")
    return items


def build(args):
    doc = Doc()
    doc.h(1, "Infer and Adapt on Cassie: the report from the artefacts", "top")
    doc.p("Generated by `scripts/make_report.py` from committed result files only: nothing is trained or simulated "
          "to make it. Every table and figure names the files it comes from and the commit, budget, seeds and "
          "machine those files record ('unknown' where a file does not say). The paper's figures (Infer and Adapt, "
          "`infer-and-adapt.tex`) stand beside ours where it has one. Intervals: mean over seeds ± the half width "
          "of the 95 % Student-t interval; with one seed, the value alone (or, where named, the interval over "
          "evaluation episodes).")
    sections = []
    if not args.only_pipeline:
        sections = ["1. Learning curves", "2. Expert and IRL agent", "3. IPMD on the pendulum", "4. Reward analysis",
                    "5. Adaptation on rough terrain", "6. Robustness envelopes", "7. Benchmarks, cost and timing"]
    if args.pipeline:
        sections.append("8. Pipeline run")
    sections.append("Gaps")
    doc.ul(sections)
    agents = shipped_agents()
    provs = provenance_files()
    if not args.only_pipeline:
        section_learning_curves(doc, agents)
        section_agents(doc, agents)
        section_pendulum(doc)
        section_analysis(doc, provs)
        doc.h(2, "5. Adaptation on rough terrain (stage four)", "adaptation")
        doc.p("Through `scripts/plot_adaptation.py`'s readers, statistics and figures: SAC from scratch on each "
              "terrain with each reward, evaluated on held-out maps; the flat-ground policies zero-shot beside. "
              "The paper's table: single runs of r_h and r_h + r_θ at 5·10⁶ samples.")
        section_adaptation(doc, os.path.join(ROOT, "studies", "adaptation"),
                           sorted(glob.glob(os.path.join(ROOT, "studies", "zero_shot", "*.yaml"))), "adaptation",
                           plan=adaptation_plan())
        section_robustness(doc, provs)
        section_cost(doc, agents)
    if args.pipeline:
        section_pipeline(doc, Pipeline(args.pipeline))
    doc.h(2, "Gaps", "gaps")
    doc.p("What this report cannot show from the artefacts, and what would fill it:")
    doc.ul(gaps(args, agents) if not args.only_pipeline else
           ["Shipped artefacts left out (`--only-pipeline`)."])
    return doc


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 usage="%(prog)s [--out DIR] [--pipeline RUN_DIR] [--only-pipeline]")
    ap.add_argument("--out", metavar="DIR", help=f"output folder (default: {DEFAULT_OUT} under the repository root)")
    ap.add_argument("--pipeline", metavar="RUN_DIR", help="a pipeline run's folder with manifest.yaml")
    ap.add_argument("--only-pipeline", action="store_true", help="leave the shipped artefacts' sections out")
    a = ap.parse_args()
    if a.only_pipeline and not a.pipeline:
        ap.error("--only-pipeline needs --pipeline RUN_DIR")
    out = a.out or os.path.join(ROOT, DEFAULT_OUT)
    os.makedirs(out, exist_ok=True)
    doc = build(a)
    doc.write_figures(os.path.join(out, "figures"))
    md = doc.markdown()
    page = doc.html("Infer and Adapt on Cassie: report")
    with open(os.path.join(out, "report.md"), "w", encoding="utf-8") as f:
        f.write(md)
    with open(os.path.join(out, "report.html"), "w", encoding="utf-8") as f:
        f.write(page)
    note(f"wrote {os.path.join(out, 'report.md')} and report.html ({len(page.encode('utf-8')) / 1e6:.2f} MB), "
         f"{doc.n_table} tables, {doc.n_figure} figures (figures/ beside them)")


if __name__ == "__main__":
    main()
