#!/usr/bin/python3
"""Copies the small artefacts of a finished pipeline run (scripts/reproduce.py's OUT) into a folder
of the repository, so that the run's results outlive the machine and the report can be made from
them (scripts/make_report.py --pipeline DEST):

  scripts/ship_pipeline.py OUT DEST [--max-mb 2]

Kept, in OUT's layout: the manifest (its paths rewritten to DEST), each stage's STAGE.yaml (inputs,
config, commands, binaries and their sha256, wall time) and log, and every exported network,
metrics, provenance, evaluation, ranking, trace and figure file (.yaml .csv .txt .png .md .html
.traj) up to --max-mb each. Left out, and listed with their sizes in DEST/SHIPPED.yaml:
checkpoints and replay buffers, bags and transition files, Torch archives, superseded runs, ROS
homes, the run's own report folder (make the report from DEST instead), anything larger. DEST
must not exist or must hold an earlier copy (SHIPPED.yaml), which is replaced.
"""
import argparse
import datetime
import hashlib
import os
import shutil
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
KEEP = (".yaml", ".csv", ".txt", ".png", ".md", ".html", ".traj")
SKIP_DIRS = ("checkpoints", "ros_home", "log", "work")  # work: run_study's scratch; its artefacts/ copy is kept


def rel(p):
    p = os.path.abspath(p)
    return os.path.relpath(p, ROOT) if p.startswith(ROOT + os.sep) else p


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def rewrite(node, prefixes):
    if isinstance(node, dict):
        return {k: rewrite(v, prefixes) for k, v in node.items()}
    if isinstance(node, list):
        return [rewrite(v, prefixes) for v in node]
    if isinstance(node, str):
        for p in prefixes:
            if node == p.rstrip("/"):
                return "."
            if node.startswith(p):
                return node[len(p):]
    return node


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", help="the pipeline run folder (scripts/reproduce.py --out)")
    ap.add_argument("dest", help="the folder in the repository to copy into (e.g. studies/pipeline_small)")
    ap.add_argument("--max-mb", type=float, default=2.0, help="largest file kept, MB (default 2)")
    a = ap.parse_args()
    out, dest = os.path.abspath(a.out), os.path.abspath(a.dest)
    manifest = os.path.join(out, "manifest.yaml")
    if not os.path.exists(manifest):
        sys.exit("ship_pipeline: %s has no manifest.yaml; pass the folder scripts/reproduce.py wrote" % a.out)
    with open(manifest) as f:
        doc = yaml.safe_load(f)
    unfinished = [s for s, st in (doc.get("states") or {}).items() if st != "done" and s != "report"]
    if os.path.exists(dest) and not os.path.exists(os.path.join(dest, "SHIPPED.yaml")):
        sys.exit("ship_pipeline: %s exists and is not an earlier copy (no SHIPPED.yaml); choose another folder" % a.dest)
    tmp = dest + ".partial"
    shutil.rmtree(tmp, ignore_errors=True)
    kept, left = {}, {}
    limit = a.max_mb * 1e6
    for base, dirs, files in os.walk(out):
        r = os.path.relpath(base, out)
        parts = [] if r == "." else r.split(os.sep)
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and ".superseded-" not in d and d != "report")
        for d in [d for d in os.listdir(base) if os.path.isdir(os.path.join(base, d)) and d not in dirs]:
            size = sum(os.path.getsize(os.path.join(b, f)) for b, _, fs in os.walk(os.path.join(base, d)) for f in fs)
            left[os.path.join(*(parts + [d])) + "/"] = size
        for name in sorted(files):
            src = os.path.join(base, name)
            key = os.path.join(*(parts + [name]))
            size = os.path.getsize(src)
            if name == "manifest.yaml" and not parts:
                continue
            if name.endswith(KEEP) and size <= limit and name != ".lock":
                dst = os.path.join(tmp, key)
                os.makedirs(os.path.dirname(dst), exist_ok=True)
                shutil.copy2(src, dst)
                kept[key] = {"bytes": size, "sha256": sha256(src)}
            else:
                left[key] = size
    prefixes = [rel(out) + "/", out + "/"]
    shipped_doc = rewrite(doc, prefixes)
    shipped_doc.setdefault("pipeline", {})["shipped_from"] = rel(out)
    os.makedirs(tmp, exist_ok=True)
    with open(os.path.join(tmp, "manifest.yaml"), "w") as f:
        f.write("# scripts/reproduce.py's manifest of this run, its paths relative to this folder "
                "(scripts/ship_pipeline.py)\n")
        yaml.safe_dump(shipped_doc, f, sort_keys=False)
    with open(os.path.join(tmp, "SHIPPED.yaml"), "w") as f:
        f.write("# scripts/ship_pipeline.py: what of the pipeline run was copied here and what was left out\n")
        yaml.safe_dump({"from": rel(out), "copied": datetime.datetime.now(datetime.timezone.utc).isoformat(
            timespec="seconds"), "command": "scripts/ship_pipeline.py %s %s" % (rel(out), rel(dest)),
            "unfinished_stages": unfinished, "max_bytes_per_file": int(limit),
            "kept": kept, "left_out_bytes": left,
            "left_out_total_bytes": sum(left.values())}, f, sort_keys=False)
    shutil.rmtree(dest, ignore_errors=True)
    os.rename(tmp, dest)
    print("ship_pipeline: %d files (%.1f MB) into %s; left out %d entries (%.1f MB: checkpoints, bags, buffers, logs)%s"
          % (len(kept), sum(v["bytes"] for v in kept.values()) / 1e6, rel(dest), len(left),
             sum(left.values()) / 1e6, "; unfinished stages: %s" % unfinished if unfinished else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
