#!/usr/bin/python3
"""Test of scripts/make_report.py (the report generated from the shipped artefacts).

    /usr/bin/python3 test/report/test_report.py

1. generates the report into a temporary folder from the shipped artefacts, with a fake pipeline
   manifest of three seeds pointing at the shipped files, and (twice: the bytes must be the same) with a
   manifest that lacks stages (they must read "not run"); the shipped sections of the first two must
   agree figure for figure and table for table; a committed docs/report/report.md that differs from the
   fresh one is reported as a NOTE (the artefacts move on; regenerate), not a failure;
2. renders each report.html in headless Chromium (chromium-headless-shell, Debian's package; installed
   here with apt-get when missing and possible) and reads the verdict the page's inline check writes
   into #report-check: every <img> decoded (naturalWidth > 0), every <table> with filled body rows and
   no empty cell; also that the page fetches nothing (every image a data URI, no external URL) and
   stays under 5 MB. Without an installable Chromium this part prints SKIP and the rest still runs;
3. reads the numbers in report.md's tables and compares them with the artefacts, parsed here on their
   own (YAML/CSV, and a regex for the provenance files), to the printed precision.
Exit status 0 when every check passes, 1 otherwise.
"""
import csv
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "make_report.py")
PY = "/usr/bin/python3"

# the paper's figures (infer-and-adapt.tex), restated here on their own
PAPER_EXPERT, PAPER_IRL = 447.2, 482.87
PAPER_SPEED = {"random": (0.2617, 0.6249), "gradual": (0.3970, 0.8015), "gravel": (0.4132, 0.9106)}
T975 = {1: 12.706205, 2: 4.302653, 3: 3.182446, 4: 2.776445, 5: 2.570582, 6: 2.446912, 7: 2.364624,
        8: 2.306004, 9: 2.262157, 10: 2.228139}

failures = []
passes = 0


def check(ok, what):
    global passes
    if ok:
        passes += 1
    else:
        failures.append(what)
        print(f"  FAIL {what}")
    return ok


def section(title):
    print(f"[test_report] {title}")


# ---------------------------------------------------------------------------------------------------
# independent readers

def yaml_file(path):
    with open(path) as f:
        return yaml.safe_load(f)


def scalar(path, key):
    """a top-level scalar of a provenance file by regex (one of them is not valid YAML)"""
    with open(path) as f:
        m = re.search(rf"^{key}:\s*([^#\n]+?)\s*(#.*)?$", f.read(), re.M)
    return m.group(1).strip() if m else None


def csv_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean_ci(values):
    v = [float(x) for x in values]
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, 0.0
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
    return m, T975[len(v) - 1] * sd / math.sqrt(len(v))


# ---------------------------------------------------------------------------------------------------
# report.md's tables

def split_row(line):
    cells, cur, i = [], "", 0
    body = line.strip()[1:-1]
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body) and body[i + 1] == "|":
            cur += "|"
            i += 2
            continue
        if body[i] == "|":
            cells.append(cur.strip())
            cur = ""
        else:
            cur += body[i]
        i += 1
    cells.append(cur.strip())
    return cells


def md_tables(md):
    """{table id: (header, rows)} from the `<!-- table:ID -->` markers"""
    out = {}
    lines = md.splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"^<!-- table:(\S+) -->$", line)
        if not m:
            continue
        block = []
        for nxt in lines[i + 1:]:
            if not nxt.startswith("|"):
                break
            block.append(nxt)
        header = split_row(block[0])
        rows = [split_row(b) for b in block[2:]]
        out[m.group(1)] = (header, rows)
    return out


NUM = re.compile(r"-?\d[\d,]*(?:\.\d+)?")


def numbers(cell):
    """the numbers in a cell with their decimals: [(value, decimals)]"""
    out = []
    for tok in NUM.findall(cell):
        t = tok.replace(",", "")
        out.append((float(t), len(t.split(".")[1]) if "." in t else 0))
    return out


def close(cell, value, what, index=0):
    """the index-th number of the cell equals value to the cell's printed precision"""
    ns = numbers(cell)
    if not check(len(ns) > index, f"{what}: no number #{index} in '{cell}'"):
        return False
    got, d = ns[index]
    return check(abs(got - value) <= 0.5 * 10 ** -d + 1e-9, f"{what}: table '{cell}' vs artefact {value!r}")


def pm_close(cell, values, what):
    """a 'mean ± half' cell (or the value alone for one value) against the values' 95 % t interval"""
    m, h = mean_ci(values)
    ok = close(cell, m, what + " (mean)")
    if len(values) > 1:
        ok = close(cell, h, what + " (interval)", 1) and ok
    return ok


def col(header, name):
    return header.index(name)


def row_by(rows, keys):
    for r in rows:
        if all(r[i] == v for i, v in keys.items()):
            return r
    return None


# ---------------------------------------------------------------------------------------------------
# 1. generation

def generate(out, *extra):
    t0 = time.time()
    p = subprocess.run([PY, SCRIPT, "--out", out] + list(extra), capture_output=True, text=True, cwd=ROOT)
    ok = check(p.returncode == 0, f"make_report {' '.join(extra)} exits 0 (rc {p.returncode}: {p.stderr[-800:]})")
    for name in ("report.md", "report.html"):
        ok = check(os.path.isfile(os.path.join(out, name)), f"{out}/{name} written") and ok
    print(f"  generated {out} in {time.time() - t0:.1f} s")
    return ok


def fake_pipeline(d, full=True):
    """a manifest whose three 'seeds' are the shipped expert and IRL files (repository-relative paths) and
    whose analysis seeds are copies of the shipped analyses (paths relative to the run folder)"""
    os.makedirs(d, exist_ok=True)
    pol = "config/policies"
    expert = {"policy": f"{pol}/expert_mlp.yaml", "metrics": f"{pol}/expert_metrics.csv",
              "eval": f"{pol}/expert_eval.yaml", "run_dir": "runs/expert"}
    ipmd = {"policy": f"{pol}/irl_policy_mlp.yaml", "reward": "config/rewards/reward_mlp.yaml",
            "metrics": f"{pol}/irl_metrics.csv", "eval": f"{pol}/irl_eval.yaml", "run_dir": "runs/ipmd"}
    e = yaml_file(os.path.join(ROOT, pol, "expert_eval.yaml"))["mean_episodic_return"]
    i = yaml_file(os.path.join(ROOT, pol, "irl_eval.yaml"))["mean_episodic_return"]
    stages = {"expert": {"wall_seconds": 12.5, "samples": 4000, "seeds": {str(k): dict(expert) for k in range(3)}}}
    if full:
        stages["ipmd"] = {"wall_seconds": 20.25, "samples": 4000, "seeds": {str(k): dict(ipmd) for k in range(3)}}
        stages["irl_eval"] = {"ratio": {"per_seed": {str(k): i / e for k in range(3)}, "mean": i / e, "ci95": 0.0}}
        seeds = {}
        src = os.path.join(ROOT, "docs", "figures", "analysis")
        for k, base in enumerate(["mean", "mean", "zero"]):
            sd = os.path.join(d, "analysis", f"s{k}")
            os.makedirs(sd, exist_ok=True)
            shutil.copy(os.path.join(src, f"ranking_{base}_baseline.csv"), os.path.join(sd, "ranking.csv"))
            shutil.copy(os.path.join(src, f"summary_{base}_baseline.yaml"), os.path.join(sd, "summary.yaml"))
            seeds[str(k)] = {"dir": f"analysis/s{k}", "ranking": f"analysis/s{k}/ranking.csv"}
        with open(os.path.join(d, "analysis", "rank_correlation.yaml"), "w") as f:
            yaml.safe_dump({"method": "spearman", "pairs": {"0-1": 1.0, "0-2": 0.53, "1-2": 0.53}, "mean": 0.687},
                           f, sort_keys=True)
        stages["analysis"] = {"seeds": seeds, "rank_correlation": "analysis/rank_correlation.yaml"}
        stages["adaptation"] = {"dir": "studies/adaptation", "runs": []}
    doc = {"pipeline": {"preset": "smoke", "commit": "abc1234", "machine": "test machine, 2 cores",
                        "started": "2026-12-15T10:00:00Z"}, "stages": stages}
    with open(os.path.join(d, "manifest.yaml"), "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    return doc


# ---------------------------------------------------------------------------------------------------
# 2. the browser

def chromium():
    for c in ("chromium-headless-shell", "/usr/lib/chromium/headless_shell", "chromium", "chromium-browser"):
        p = shutil.which(c) or (c if os.path.isabs(c) and os.access(c, os.X_OK) else None)
        if p:
            return p
    if shutil.which("apt-get") and os.geteuid() == 0:
        print("  chromium-headless-shell missing: installing it with apt-get")
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", "chromium-headless-shell"],
                       capture_output=True, env=env)
        if not shutil.which("chromium-headless-shell"):
            subprocess.run(["apt-get", "update", "-qq"], capture_output=True, env=env)
            subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", "chromium-headless-shell"],
                           capture_output=True, env=env)
        return shutil.which("chromium-headless-shell")
    return None


def browser_check(browser, page, profile):
    with open(page, encoding="utf-8") as f:
        text = f.read()
    size = os.path.getsize(page)
    check(size < 5e6, f"{page}: {size / 1e6:.2f} MB < 5 MB")
    srcs = re.findall(r"<img[^>]*\ssrc=\"([^\"]*)\"", text)
    check(all(s.startswith("data:image/png;base64,") for s in srcs), f"{page}: every <img> is a data URI")
    check(not re.search(r"(src|href)=\"(https?:)?//|url\((https?:)?//|@import|<link\b", text),
          f"{page}: nothing fetched from outside (no external src/href/url/@import/<link>)")
    args = [browser, "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", f"--user-data-dir={profile}",
            "--virtual-time-budget=15000", "--dump-dom", "file://" + os.path.abspath(page)]
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True, timeout=120)
    m = re.search(r"<div id=\"report-check\"([^>]*)>([^<]*)</div>", p.stdout)
    if not check(m is not None, f"{page}: Chromium's DOM has #report-check (rc {p.returncode}, "
                                f"stderr {p.stderr[-300:]!r})"):
        return
    attrs = dict(re.findall(r"(data-[a-z]+)=\"([^\"]*)\"", m.group(1)))
    n_img = len(srcs)
    n_tab = len(re.findall(r"<table\b", text))
    print(f"  Chromium ({time.time() - t0:.1f} s): {m.group(2)}")
    check(attrs.get("data-verdict") == "OK", f"{page}: the page's check says OK ({m.group(2)})")
    check(attrs.get("data-images") == str(n_img) and n_img > 0, f"{page}: {n_img} images checked in the browser")
    check(attrs.get("data-tables") == str(n_tab) and n_tab > 0, f"{page}: {n_tab} tables checked in the browser")


# ---------------------------------------------------------------------------------------------------
# 3. the numbers

def check_captions(md, what):
    caps = [l for l in md.splitlines() if re.match(r"^\*\*(Table|Figure) \d+\.\*\*", l)]
    bad = [c[:60] for c in caps if not all(w in c for w in ("Commit ", "budget ", "seeds ", "machine "))]
    check(caps and not bad, f"{what}: all {len(caps)} captions name commit, budget, seeds and machine {bad}")
    figs = re.findall(r"!\[[^\]]*\]\((figures/[^)]+\.png)\)", md)
    return figs


def check_shipped(md, out):
    t = md_tables(md)
    pol = os.path.join(ROOT, "config", "policies")
    # expert vs IRL
    h, rows = t["expert_irl"]
    evals = {}
    for key, label in (("expert", "expert"), ("irl", "IRL agent"), ("expert_dr", "randomised expert")):
        ev = yaml_file(os.path.join(pol, f"{key}_eval.yaml"))
        evals[key] = ev
        prov = os.path.join(pol, f"{key}_provenance.yaml")
        r = row_by(rows, {0: label})
        if not check(r is not None, f"expert_irl: row {label}"):
            continue
        close(r[col(h, "episodic r_I")], ev["mean_episodic_return"], f"{label} episodic r_I")
        close(r[col(h, "per-step r_I")], ev["mean_step_reward"], f"{label} per-step r_I")
        close(r[col(h, "forward speed (m/s)")], ev["forward_speed"], f"{label} speed")
        close(r[col(h, "mean length (steps)")], ev["mean_length"], f"{label} length")
        check(r[col(h, "falls")] == f"{ev['falls']}/{ev['episodes']}", f"{label} falls")
        close(r[col(h, "samples")], float(scalar(prov, "samples")), f"{label} samples")
        check(r[col(h, "seed")] == scalar(prov, "seed"), f"{label} seed")
    r = row_by(rows, {0: "IRL agent"})
    close(r[col(h, "episodic r_I / expert's")],
          evals["irl"]["mean_episodic_return"] / evals["expert"]["mean_episodic_return"], "IRL / expert")
    close(r[col(h, "paper: episodic reward")], PAPER_IRL, "paper IRL")
    close(r[col(h, "paper: / expert's")], PAPER_IRL / PAPER_EXPERT, "paper ratio")
    close(row_by(rows, {0: "expert"})[col(h, "paper: episodic reward")], PAPER_EXPERT, "paper expert")
    # learning curves
    h, rows = t["learning_curves"]
    for key, label in (("expert", "expert"), ("irl", "IRL agent"), ("expert_dr", "randomised expert")):
        m = [r for r in csv_rows(os.path.join(pol, f"{key}_metrics.csv")) if r["eval_return"] != "nan"]
        r = row_by(rows, {0: label})
        close(r[col(h, "last evaluation return")], float(m[-1]["eval_return"]), f"{label} last eval")
        close(r[col(h, "last evaluation at")], float(m[-1]["step"]), f"{label} last eval step")
        best = max(m, key=lambda x: float(x["eval_return"]))
        close(r[col(h, "best evaluation return")], float(best["eval_return"]), f"{label} best eval")
        shipped = scalar(os.path.join(pol, f"{key}_provenance.yaml"), "samples")
        at = [x for x in m if float(x["step"]) == float(shipped)]
        cell = r[col(h, "evaluation return at the shipped samples")]
        if at:
            close(cell, float(at[0]["eval_return"]), f"{label} eval at shipped")
        else:
            check(cell.startswith("not logged"), f"{label}: no evaluation at {shipped}: '{cell}'")
    # rank_reward
    rank = yaml_file(os.path.join(ROOT, "config", "rewards", "reward_rank.yaml"))
    h, rows = t["reward_rank"]
    for k in ("expert", "random", "falling"):
        close(row_by(rows, {0: k})[1], rank[k]["mean_r_theta"], f"rank_reward {k}")
    # analysis
    an = os.path.join(ROOT, "docs", "figures", "analysis")
    h, rows = t["analysis_groups"]
    for base in ("zero", "mean"):
        groups = [r for r in csv_rows(os.path.join(an, f"ranking_{base}_baseline.csv")) if r["level"] == "group"]
        for g in groups:
            r = row_by(rows, {0: g["rank"]})
            check(r[col(h, f"{base} baseline: group")] == g["name"], f"{base} group rank {g['rank']}")
            close(r[col(h, f"{base} baseline: mean |attr|")], float(g["mean_abs"]), f"{base} {g['name']}")
        dims = {r["name"]: r for r in csv_rows(os.path.join(an, f"ranking_{base}_baseline.csv"))
                if r["level"] == "dimension"}
        hp, prow = t["analysis_paper"]
        for feature in ("com_velocity.lateral", "pelvis_pitch", "foot_force.left", "foot_force.right"):
            r = row_by(prow, {1: feature})
            check(r[col(hp, f"{base} baseline: rank of {len(dims)}")] == dims[feature]["rank"],
                  f"{base} rank {feature}")
        s = yaml_file(os.path.join(an, f"summary_{base}_baseline.yaml"))
        hf, frows = t["analysis_fit"]
        r = row_by(frows, {0: f"{base} baseline"})
        c = r[col(hf, "held-out episodes R² / RMSE")]
        close(c, s["fit"]["holdout_episodes"]["r2"], f"{base} hold-out R²")
        close(c, s["fit"]["holdout_episodes"]["rmse"], f"{base} hold-out RMSE", 1)
    # adaptation
    check_adaptation(t, "adaptation", os.path.join(ROOT, "studies", "adaptation"))
    h, rows = t["adaptation_zero_shot"]
    for path in sorted(glob.glob(os.path.join(ROOT, "studies", "zero_shot", "*.yaml"))):
        z = yaml_file(path)
        r = row_by(rows, {0: z["terrain"], 1: os.path.basename(z["policy"])})
        if check(r is not None, f"zero-shot row {path}"):
            close(r[col(h, "mean speed (m/s)")], z["summary"]["mean_speed"]["mean"], f"zero-shot {path}")
            close(r[col(h, "mean speed (m/s)")], z["summary"]["mean_speed"]["ci95"], f"zero-shot ci {path}", 1)
            check(r[col(h, "falls")] == f"{z['summary']['falls']}/{z['episodes']}", f"zero-shot falls {path}")
    # robustness
    h, rows = t["robustness_envelopes"]
    labels = {"expert": "expert", "irl": "IRL agent", "expert_dr": "randomised expert"}
    for key, label in labels.items():
        d = yaml_file(os.path.join(ROOT, "docs", "robustness", key, "robustness.yaml"))
        for s in d["sweeps"]:
            r = next(x for x in rows if x[0].split(" (")[0] == s["name"])
            cell = r[col(h, label)]
            if s.get("envelope") is None:
                check(cell == "falls at nominal", f"robustness {label} {s['name']}: '{cell}'")
            else:
                lo, hi = s["envelope"]
                want = f"{lo:g}–{hi:g} {s['unit']}".strip()
                check(cell == want, f"robustness {label} {s['name']}: '{cell}' vs artefact '{want}'")
        ha, arows = t["robustness_aim"]
        for a in d.get("aim", []):
            r = row_by(arows, {0: a["sweep"]})
            check(r[col(ha, label)] == f"{'met' if a['met'] else 'missed'} ({a['falls']} falls)",
                  f"robustness aim {label} {a['sweep']}")
    # cost and soak
    h, rows = t["cost"]
    for key, label in (("expert", "expert"), ("irl", "IRL agent")):
        prov = os.path.join(pol, f"{key}_provenance.yaml")
        r = row_by(rows, {0: label})
        close(r[col(h, "wall time (s)")], float(scalar(prov, "wall_seconds")), f"cost {label} wall")
        close(r[col(h, "throughput")], float(scalar(prov, "samples")) / float(scalar(prov, "wall_seconds")),
              f"cost {label} samples/s")
    soak = yaml_file(os.path.join(ROOT, "docs", "soak", "summary_15min.yaml"))
    h, rows = t["soak_streams_15min"]
    for name, s in soak["streams"].items():
        close(row_by(rows, {0: name})[col(h, "mean rate (Hz)")], s["mean_hz"], f"soak {name}")
    # the pendulum's ground truth (docs/pendulum/ipmd_pendulum.yaml), or its gap said
    pend = os.path.join(ROOT, "docs", "pendulum", "ipmd_pendulum.yaml")
    gaps = md.split("## Gaps")[-1]
    if os.path.isfile(pend):
        d = yaml_file(pend)["ipmd_pendulum_v1"]
        h, prow = t["pendulum"]
        check(len(prow) == len(d["settings"]), f"pendulum: {len(prow)} rows for {len(d['settings'])} settings")
        for st in d["settings"]:
            r = row_by(prow, {0: st["name"]})
            if not check(r is not None, f"pendulum row {st['name']}"):
                continue
            close(r[col(h, "IRL return (true)")], st["irl_return"], f"pendulum {st['name']} return")
            close(r[col(h, "of the way")], 100 * st["progress"], f"pendulum {st['name']} progress")
            close(r[col(h, "Pearson, visited")], st["pearson_visited"], f"pendulum {st['name']} Pearson visited")
            close(r[col(h, "Pearson, box")], st["pearson_box"], f"pendulum {st['name']} Pearson box")
        check("IPMD on the pendulum" not in gaps, "the pendulum is not listed as a gap")
    else:
        check("IPMD on the pendulum" in gaps, "the pendulum is listed as a gap")
    # the benchmarks (docs/bench/*.yaml): every figure of every file in its table
    bench = sorted(glob.glob(os.path.join(ROOT, "docs", "bench", "*.yaml")))
    for path in bench:
        d = yaml_file(path)["bench_record_v1"]
        tid = "bench_" + os.path.basename(path)[:-5]
        if not check(tid in t, f"benchmark table {tid}"):
            continue
        h, brows = t[tid]
        check(len(brows) == len(d["figures"]), f"{tid}: {len(brows)} rows for {len(d['figures'])} figures")
        for k, v in d["figures"].items():
            r = row_by(brows, {0: k})
            if not check(r is not None, f"{tid} row {k}"):
                continue
            if not math.isfinite(v):
                check(r[col(h, "value")] == "n/a", f"{tid} {k}: a non-finite figure shows n/a")
                continue
            got = float(r[col(h, "value")])
            check(abs(got - v) <= 5e-4 * abs(v) + 1e-12, f"{tid} {k}: table {got} vs artefact {v}")
            check(r[col(h, "unit")] == str(d["units"][k]), f"{tid} {k} unit")
    check(bool(bench) != ("Benchmarks" in gaps), "the benchmarks are listed as a gap exactly when docs/bench/ is empty")


def check_adaptation(t, tag, study):
    runs = {}
    for d in sorted(glob.glob(os.path.join(study, "*", "evaluation.yaml"))):
        info = yaml_file(os.path.join(os.path.dirname(d), "run.yaml"))
        runs.setdefault((info["terrain"], info["reward"]), []).append((info["seed"], yaml_file(d), info))
    h, rows = t[f"{tag}_study"]
    for (terrain, reward), rs in runs.items():
        r = next((x for x in rows if x[0] == terrain and x[1].split(" (")[0] == reward), None)
        if not check(r is not None, f"{tag}: row {terrain} {reward}"):
            continue
        pm_close(r[col(h, "mean speed (m/s)")], [e["summary"]["mean_speed"]["mean"] for _, e, _ in rs],
                 f"{tag} {terrain} {reward} mean speed")
        pm_close(r[col(h, "flight fraction")], [e["summary"]["flight_fraction"]["mean"] for _, e, _ in rs],
                 f"{tag} {terrain} {reward} flight fraction")
        falls = sum(e["summary"]["falls"] for _, e, _ in rs)
        episodes = sum(e["episodes"] for _, e, _ in rs)
        check(r[col(h, "falls")] == f"{falls}/{episodes}", f"{tag} {terrain} {reward} falls")
        sine = [yaml_file(os.path.join(study, f"{terrain}-{reward}-s{s}", "eval_sine.yaml")) for s, _, _ in rs]
        pm_close(r[col(h, "sine zero-shot: mean speed (m/s)")], [x["summary"]["mean_speed"]["mean"] for x in sine],
                 f"{tag} {terrain} {reward} sine")
        paper = {"hand": 0, "hand_learned": 1}.get(reward)
        if paper is not None and terrain in PAPER_SPEED:
            close(r[col(h, "paper: mean speed (m/s)")], PAPER_SPEED[terrain][paper], f"{tag} paper {terrain} {reward}")
        hs, srows = t[f"{tag}_seeds"]
        for seed, e, info in rs:
            sr = row_by(srows, {0: terrain, 1: reward, 2: str(seed)})
            if check(sr is not None, f"{tag} seed row {terrain} {reward} {seed}"):
                close(sr[col(hs, "mean speed (m/s)")], e["summary"]["mean_speed"]["mean"], f"{tag} seed {seed} speed")
                close(sr[col(hs, "steps walked")], e["summary"]["length"]["mean"], f"{tag} seed {seed} length")
                close(sr[col(hs, "samples")], info["samples"], f"{tag} seed {seed} samples")
    h, rows = t[f"{tag}_paper"]
    names = {"random": "perturbed (random)", "gradual": "gradual", "gravel": "gravel"}
    for terrain, (base, adapt) in PAPER_SPEED.items():
        r = row_by(rows, {0: names[terrain]})
        close(r[col(h, "paper: r_h")], base, f"{tag} paper {terrain} r_h")
        close(r[col(h, "paper: r_h + r_θ")], adapt, f"{tag} paper {terrain} r_h + r_θ")
        for reward, name in (("hand", "here: r_h"), ("hand_learned", "here: r_h + 0.02 r_θ")):
            rs = runs.get((terrain, reward))
            if rs:
                pm_close(r[col(h, name)], [e["summary"]["mean_speed"]["mean"] for _, e, _ in rs],
                         f"{tag} ours {terrain} {reward}")
            else:
                check(r[col(h, name)] == "not run", f"{tag} {terrain} {reward}: not run")


def check_pipeline(md, doc, run_dir):
    t = md_tables(md)
    pol = os.path.join(ROOT, "config", "policies")
    h, rows = t["pipeline_stages"]
    for name in ("expert", "ipmd", "irl_eval", "analysis", "adaptation"):
        r = row_by(rows, {0: name})
        check(r[1] == "run", f"pipeline stage {name} run")
    close(row_by(rows, {0: "expert"})[col(h, "wall time (s)")], 12.5, "pipeline expert wall")
    h, rows = t["pipeline_agents"]
    for stage, label, key in (("expert", "expert", "expert"), ("ipmd", "IRL agent", "irl")):
        ev = yaml_file(os.path.join(pol, f"{key}_eval.yaml"))
        for k in range(3):
            r = row_by(rows, {0: label, 1: str(k)})
            close(r[col(h, "episodic r_I")], ev["mean_episodic_return"], f"pipeline {label} seed {k}")
        r = next(x for x in rows if x[0] == label and x[1].startswith("mean"))
        pm_close(r[col(h, "episodic r_I")], [ev["mean_episodic_return"]] * 3, f"pipeline {label} mean")
        pm_close(r[col(h, "per-step r_I")], [ev["mean_step_reward"]] * 3, f"pipeline {label} per step")
        check(r[col(h, "falls")] == f"{3 * ev['falls']}/{3 * ev['episodes']}", f"pipeline {label} falls")
    h, rows = t["pipeline_ratio"]
    ratio = doc["stages"]["irl_eval"]["ratio"]
    for k, v in ratio["per_seed"].items():
        r = row_by(rows, {0: k})
        close(r[col(h, "ratio (manifest)")], v, f"pipeline ratio seed {k}")
        close(r[col(h, "ratio from the eval files")], v, f"pipeline ratio recomputed seed {k}")
        close(r[col(h, "paper")], PAPER_IRL / PAPER_EXPERT, "pipeline paper ratio")
    h, rows = t["pipeline_analysis_groups"]
    per = {}
    for k in range(3):
        for g in csv_rows(os.path.join(run_dir, "analysis", f"s{k}", "ranking.csv")):
            if g["level"] == "group":
                per.setdefault(g["name"], []).append((int(g["rank"]), float(g["mean_abs"])))
    for name, vals in per.items():
        r = row_by(rows, {0: name})
        for k in range(3):
            check(r[col(h, f"rank, seed {k}")] == str(vals[k][0]), f"pipeline rank {name} seed {k}")
        ranks = [v[0] for v in vals]
        check(r[col(h, "rank range")] == f"{min(ranks)}–{max(ranks)}", f"pipeline rank range {name}")
        pm_close(r[col(h, "mean |attr|")], [v[1] for v in vals], f"pipeline mean |attr| {name}")
    h, rows = t["pipeline_rank_correlation"]
    close(row_by(rows, {0: "mean"})[1], 0.687, "pipeline rank correlation mean")
    h, rows = t["pipeline_curves"]
    m = [r for r in csv_rows(os.path.join(pol, "expert_metrics.csv")) if r["eval_return"] != "nan"]
    r = next(x for x in rows if x[0] == "expert" and x[1].startswith("mean"))
    pm_close(r[col(h, "last evaluation return")], [float(m[-1]["eval_return"])] * 3, "pipeline expert last eval")
    check_adaptation(t, "pipeline_adaptation", os.path.join(ROOT, "studies", "adaptation"))


SHIPPED_PIPELINE = os.path.join(ROOT, "studies", "pipeline_small")  # scripts/ship_pipeline.py's copy of a run


def check_real_pipeline(md, run_dir):
    """a shipped pipeline run's report against its own files: every seed's episodic r_I (expert and
    IRL agent), the IRL/expert ratio per seed, and every seed's group ranks"""
    doc = yaml_file(os.path.join(run_dir, "manifest.yaml"))
    st = doc["stages"]
    t = md_tables(md)
    h, rows = t["pipeline_agents"]
    for stage, label in (("expert_eval", "expert"), ("irl_eval", "IRL agent")):
        for k, v in (st.get(stage) or {}).get("seeds", {}).items():
            ev = yaml_file(os.path.join(run_dir, v["eval"]))
            r = row_by(rows, {0: label, 1: str(k)})
            close(r[col(h, "episodic r_I")], ev["mean_episodic_return"], f"shipped pipeline {label} seed {k}")
    h, rows = t["pipeline_ratio"]
    for k, v in ((st.get("irl_eval") or {}).get("ratio") or {}).get("per_seed", {}).items():
        close(row_by(rows, {0: str(k)})[col(h, "ratio (manifest)")], v, f"shipped pipeline ratio seed {k}")
    h, rows = t["pipeline_analysis_groups"]
    for k, v in (st.get("analysis") or {}).get("seeds", {}).items():
        for g in csv_rows(os.path.join(run_dir, v["ranking"])):
            if g["level"] == "group":
                check(row_by(rows, {0: g["name"]})[col(h, f"rank, seed {k}")] == g["rank"],
                      f"shipped pipeline rank {g['name']} seed {k}")


def main():
    t0 = time.time()
    tmp = tempfile.mkdtemp(prefix="test_report_")
    try:
        section("1. generation")
        shipped, piped = os.path.join(tmp, "shipped"), os.path.join(tmp, "piped")
        run_dir, partial_dir = os.path.join(tmp, "run"), os.path.join(tmp, "run_partial")
        partial, again = os.path.join(tmp, "partial"), os.path.join(tmp, "partial_again")
        ok = generate(shipped)
        doc = fake_pipeline(run_dir)
        ok = generate(piped, "--pipeline", run_dir) and ok
        fake_pipeline(partial_dir, full=False)
        ok = generate(partial, "--pipeline", partial_dir, "--only-pipeline") and ok
        ok = generate(again, "--pipeline", partial_dir, "--only-pipeline") and ok
        real = os.path.join(tmp, "pipeline_small")
        have_real = os.path.isfile(os.path.join(SHIPPED_PIPELINE, "manifest.yaml"))
        if have_real:
            ok = generate(real, "--pipeline", SHIPPED_PIPELINE, "--only-pipeline") and ok
        if not ok:
            raise SystemExit(1)
        # determinism: a second generation from the same artefacts gives the same bytes; and the shipped
        # sections of the pipeline report (another process) have the same figure bytes and the same tables
        same = True
        for dirpath, _, files in os.walk(partial):
            for f in files:
                a = os.path.join(dirpath, f)
                b = os.path.join(again, os.path.relpath(a, partial))
                same = check(os.path.isfile(b) and open(a, "rb").read() == open(b, "rb").read(),
                             f"deterministic: {os.path.relpath(a, partial)} byte-identical") and same
        for f in sorted(os.listdir(os.path.join(shipped, "figures"))):
            a, b = os.path.join(shipped, "figures", f), os.path.join(piped, "figures", f)
            same = check(os.path.isfile(b) and open(a, "rb").read() == open(b, "rb").read(),
                         f"deterministic: figures/{f} byte-identical in both reports") and same
        with open(os.path.join(shipped, "report.md"), encoding="utf-8") as f:
            tables_a = md_tables(f.read())
        with open(os.path.join(piped, "report.md"), encoding="utf-8") as f:
            tables_b = md_tables(f.read())
        for tid, table in tables_a.items():
            same = check(tables_b.get(tid) == table, f"deterministic: table {tid} identical in both reports") and same
        if same:
            print("  same artefacts, same bytes: a repeated generation and the shared sections of two reports")
        with open(os.path.join(shipped, "report.md"), encoding="utf-8") as f:
            md = f.read()
        with open(os.path.join(piped, "report.md"), encoding="utf-8") as f:
            md_p = f.read()
        with open(os.path.join(partial, "report.md"), encoding="utf-8") as f:
            md_partial = f.read()
        committed = os.path.join(ROOT, "docs", "report", "report.md")
        if os.path.isfile(committed):
            with open(committed, encoding="utf-8") as f:
                if f.read() != md:
                    print("  NOTE: the committed docs/report/report.md differs from a fresh generation: "
                          "regenerate it with scripts/make_report.py")
                else:
                    print("  the committed docs/report/report.md is up to date with the artefacts")
        md_real = None
        if have_real:
            with open(os.path.join(real, "report.md"), encoding="utf-8") as f:
                md_real = f.read()
            committed = os.path.join(ROOT, "docs", "report", "pipeline_small", "report.md")
            if not os.path.isfile(committed) or open(committed, encoding="utf-8").read() != md_real:
                print("  NOTE: docs/report/pipeline_small/report.md differs from a fresh generation: regenerate it "
                      "with scripts/make_report.py --pipeline studies/pipeline_small --only-pipeline "
                      "--out docs/report/pipeline_small")
            else:
                print("  the committed docs/report/pipeline_small/report.md is up to date with studies/pipeline_small")
        for m, what, where in ((md, "shipped", shipped), (md_p, "pipeline", piped), (md_partial, "partial", partial)) + (
                ((md_real, "shipped pipeline", real),) if have_real else ()):
            figs = check_captions(m, what)
            check(all(os.path.isfile(os.path.join(where, f)) for f in figs), f"{what}: every figure file exists")
        stages = md_tables(md_partial)["pipeline_stages"][1]
        for name in ("ipmd", "irl_eval", "analysis", "adaptation"):
            check(row_by(stages, {0: name})[1] == "not run", f"partial manifest: stage {name} 'not run'")
        for heading in ("8.2", "8.3", "8.4"):
            part = md_partial.split(f"### {heading}", 1)[1].split("### ", 1)[0]
            check("not run" in part.lower(), f"partial manifest: section {heading} says not run")
        check("## 1. Learning curves" not in md_partial, "--only-pipeline leaves the shipped sections out")

        section("2. the HTML in headless Chromium")
        browser = chromium()
        if browser is None:
            print("SKIP: Chromium (chromium-headless-shell) is not installed and not installable here; the "
                  "browser checks did not run")
        else:
            for where in (shipped, piped, partial) + ((real,) if have_real else ()):
                browser_check(browser, os.path.join(where, "report.html"), os.path.join(tmp, "profile"))

        section("3. the numbers in report.md against the artefacts")
        n0 = passes
        check_shipped(md, shipped)
        check_pipeline(md_p, doc, run_dir)
        if have_real:
            check_real_pipeline(md_real, SHIPPED_PIPELINE)
        print(f"  {passes - n0} number and row checks")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"[test_report] {passes} checks passed, {len(failures)} failed ({time.time() - t0:.1f} s)")
    if failures:
        for f in failures:
            print(f"  FAILED: {f}")
        sys.exit(1)


if __name__ == "__main__":
    main()
