#!/usr/bin/python3
"""Runs an adaptation study (stage four): one YAML lists runs of terrain x reward x seed at one
sample budget; this runs the missing ones, resumes a killed one from its checkpoints, skips a
finished one, and copies each finished run's small artefacts into the repository, so that a study
accumulates across sittings and machines.

  scripts/run_study.py studies/adaptation.yaml [--only PATTERN] [--list] [--max-runs N]
                       [--samples N] [--bin DIR] [--reevaluate]

Per run (name TERRAIN-REWARD-sSEED):
  work/NAME/       train_sac's out folder: checkpoints/<step>/, metrics.csv, ... (never committed)
  artefacts/NAME/  env.yaml (the run's env config), policy_mlp.yaml, metrics.csv,
                   provenance.yaml, evaluation.yaml (eval_adaptation on held-out maps of the
                   run's terrain), eval_<terrain>.yaml (zero-shot on the study's extra
                   terrains), trace.csv (the first evaluation episode), run.yaml (the run's
                   content hash, commands and wall times)
A run is finished when artefacts/NAME/run.yaml carries the hash of its inputs (env config, SAC
config, budget, evaluation settings); a run whose inputs changed is run again from scratch.

--reevaluate trains nothing: it evaluates every finished run (of --only) again with --bin's
eval_adaptation on its committed policy_mlp.yaml and env.yaml, replaces its evaluation files and
traces, and appends the date, commit and commands to run.yaml's `reevaluations` (the evaluation of
a shipped policy after a change to the simulator or the inference, with the old figures beside
the new in the output).
"""
import argparse
import fnmatch
import hashlib
import os
import shutil
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))


def die(msg):
    sys.stderr.write("[run_study] error: " + msg + "\n")
    sys.exit(1)


def path_of(p):
    return p if os.path.isabs(p) else os.path.join(ROOT, p)


def load_yaml(path, what):
    if not os.path.exists(path):
        die("%s '%s' does not exist" % (what, path))
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except yaml.YAMLError as e:
        die("%s '%s' is not valid YAML: %s" % (what, path, e))


def atomic_write(path, text):
    """path holds text whole or not at all: a temporary beside it, synced, renamed over it (also
    scripts/reproduce.py's)"""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def expand_runs(study):
    rewards = study.get("rewards") or {}
    runs = []
    for i, entry in enumerate(study.get("runs") or []):
        for key in ("terrain", "reward", "seeds"):
            if key not in entry:
                die("runs[%d] needs '%s' (e.g. {terrain: gravel, reward: hand, seeds: [1, 2, 3]})" % (i, key))
        if entry["reward"] not in rewards:
            die("runs[%d]: reward '%s' is not one of the study's rewards: %s"
                % (i, entry["reward"], ", ".join(sorted(rewards))))
        for seed in entry["seeds"]:
            name = "%s-%s-s%d" % (entry["terrain"], entry["reward"], int(seed))
            runs.append({"name": name, "terrain": entry["terrain"], "reward": entry["reward"],
                         "reward_terms": rewards[entry["reward"]], "seed": int(seed),
                         "samples": int(entry.get("samples", study["samples"]))})
    names = [r["name"] for r in runs]
    if len(set(names)) != len(names):
        die("the study lists a run twice: " + ", ".join(sorted({n for n in names if names.count(n) > 1})))
    return runs


def run_env_config(study, run):
    env = dict(load_yaml(path_of(study["env_config"]), "env config"))
    env["terrain"] = run["terrain"]
    env["reward_terms"] = run["reward_terms"]
    return yaml.safe_dump(env, sort_keys=True)


def run_hash(env_text, sac_text, run, evaluation):
    h = hashlib.sha256()
    for part in (env_text, sac_text, str(run["samples"]), str(run["seed"]), yaml.safe_dump(evaluation, sort_keys=True)):
        h.update(part.encode())
        h.update(b"\0")
    return h.hexdigest()[:16]


def sh(cmd, log_path):
    print("[run_study]   $ " + " ".join(cmd), flush=True)
    with open(log_path, "a") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
    if rc != 0:
        die("command failed (exit %d); its output is in %s: %s" % (rc, log_path, " ".join(cmd)))


def has_checkpoint(work):
    """train_sac's checkpoint generations (checkpoints/<step>/MANIFEST.yaml), or an older layout's checkpoint.pt"""
    gens = os.path.join(work, "checkpoints")
    if os.path.isdir(gens) and any(os.path.exists(os.path.join(gens, g, "MANIFEST.yaml")) for g in os.listdir(gens)):
        return True
    return os.path.exists(os.path.join(work, "checkpoint.pt"))


def trained_samples(work):
    prov = os.path.join(work, "provenance.yaml")
    if not os.path.exists(prov):
        return 0
    try:
        with open(prov) as f:
            return int((yaml.safe_load(f) or {}).get("samples", 0))
    except (yaml.YAMLError, ValueError):
        return 0


def evaluations(run, evaluation):
    """(terrain, output, trace) of a run: its own terrain, then the study's extra (zero-shot)
    terrains; a mixed-terrain run's own evaluation is on the first extra terrain"""
    extra = [t for t in evaluation["extra_terrains"] if t != run["terrain"]]
    own = run["terrain"] if run["terrain"] != "mixed" else (extra[0] if extra else None)
    if own is None:
        die("run %s trains on mixed terrain: list a terrain under evaluation.extra_terrains" % run["name"])
    return [(own, "evaluation.yaml", "trace.csv")] + [(t, "eval_%s.yaml" % t, "trace_%s.csv" % t) for t in extra]


def evaluate(bin_dir, policy, env_path, evals, evaluation, out_dir, log):
    """runs eval_adaptation for each of evals, writing into out_dir; returns the commands"""
    commands = []
    for terrain, out, trace in evals:
        cmd = [os.path.join(bin_dir, "eval_adaptation"), policy, "--env", env_path, "--terrain", terrain,
               "--episodes", str(evaluation["episodes"]), "--first-map", str(evaluation["first_map"]),
               "--out", os.path.join(out_dir, out), "--trace", os.path.join(out_dir, trace)]
        sh(cmd, log)
        commands.append(" ".join(cmd[0:1] + [os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd[1:]]))
    return commands


def summary_of(path):
    try:
        with open(path) as f:
            return (yaml.safe_load(f) or {}).get("summary", {})
    except (OSError, yaml.YAMLError):
        return {}


def git_commit():
    """(the checkout's short commit, whether tracked files differ from it); ("unknown", False) without git"""
    try:
        h = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                           timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip() != ""
        return h or "unknown", dirty
    except (OSError, subprocess.SubprocessError):
        return "unknown", False


def reevaluate(run, evaluation, art, wd, bin_dir, index, count):
    """evaluates a finished run again on its committed artefacts (see --reevaluate)"""
    done_file = os.path.join(art, "run.yaml")
    policy, env_path = os.path.join(art, "policy_mlp.yaml"), os.path.join(art, "env.yaml")
    for f in (policy, env_path):
        if not os.path.exists(f):
            die("%s: %s is missing; a run's artefacts need it to be evaluated again" % (run["name"], f))
    evals = evaluations(run, evaluation)
    before = {out: summary_of(os.path.join(art, out)) for _, out, _ in evals}
    os.makedirs(wd, exist_ok=True)
    print("[run_study] %d/%d %s: evaluating again" % (index + 1, count, run["name"]), flush=True)
    commands = evaluate(bin_dir, policy, env_path, evals, evaluation, art, os.path.join(wd, "reevaluate.log"))
    with open(done_file) as f:
        record = yaml.safe_load(f) or {}
    commit, dirty = git_commit()
    record.setdefault("reevaluations", []).append(
        {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "commit": commit + ("+dirty" if dirty else ""),
         "commands": commands})
    atomic_write(done_file, yaml.safe_dump(record, sort_keys=False))
    for _, out, _ in evals:
        old, new = before[out], summary_of(os.path.join(art, out))
        fmt = lambda s: "falls %s, mean speed %.3f" % (s.get("falls"), s.get("mean_speed", {}).get("mean", float("nan")))
        print("[run_study]   %s: was %s, now %s" % (out, fmt(old), fmt(new)), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--only", help="run only the runs whose name matches this glob (e.g. 'gravel-*')")
    ap.add_argument("--list", action="store_true", help="list the runs and their state, run nothing")
    ap.add_argument("--max-runs", type=int, default=0, help="stop after this many runs were trained (0: all)")
    ap.add_argument("--samples", type=int, help="override the study's sample budget (tests, smoke runs)")
    ap.add_argument("--bin", default=os.path.join(ROOT, "catkin_ws/devel/lib/cassie_irl"),
                    help="folder of train_sac and eval_adaptation")
    ap.add_argument("--reevaluate", action="store_true",
                    help="train nothing: evaluate every finished run again on its committed artefacts")
    a = ap.parse_args()

    study = load_yaml(path_of(a.study), "study file")
    for key in ("artefacts", "work", "sac_config", "env_config", "samples", "rewards", "runs"):
        if key not in study:
            die("study file '%s' needs the key '%s'" % (a.study, key))
    if a.samples:
        study["samples"] = a.samples
    evaluation = {"episodes": 10, "first_map": 0, "extra_terrains": []}
    evaluation.update(study.get("evaluation") or {})
    for tool in ("eval_adaptation",) if a.reevaluate else ("train_sac", "eval_adaptation"):
        if not os.access(os.path.join(a.bin, tool), os.X_OK):
            die("%s not found in %s; build first (scripts/build.sh) or pass --bin" % (tool, a.bin))
    artefacts, work = path_of(study["artefacts"]), path_of(study["work"])
    sac_path = path_of(study["sac_config"])
    with open(sac_path) as f:
        sac_text = f.read()

    runs = expand_runs(study)
    if a.only:
        runs = [r for r in runs if fnmatch.fnmatch(r["name"], a.only)]
    trained = 0
    for i, run in enumerate(runs):
        if a.samples:
            run["samples"] = a.samples
        env_text = run_env_config(study, run)
        digest = run_hash(env_text, sac_text, run, evaluation)
        art, wd = os.path.join(artefacts, run["name"]), os.path.join(work, run["name"])
        done_file = os.path.join(art, "run.yaml")
        state = "todo"
        if os.path.exists(done_file):
            with open(done_file) as f:
                state = "done" if (yaml.safe_load(f) or {}).get("hash") == digest else "stale"
        elif has_checkpoint(wd):
            state = "partial"
        if a.list:
            print("%-40s %s" % (run["name"], state))
            continue
        if a.reevaluate:
            if state == "done":
                reevaluate(run, evaluation, art, wd, a.bin, i, len(runs))
            else:
                print("[run_study] %d/%d %s: %s, not evaluated" % (i + 1, len(runs), run["name"], state), flush=True)
            continue
        if state == "done":
            print("[run_study] %d/%d %s: finished, skipped" % (i + 1, len(runs), run["name"]), flush=True)
            continue
        if a.max_runs and trained >= a.max_runs:
            print("[run_study] --max-runs %d reached" % a.max_runs)
            break
        if state == "stale" and os.path.isdir(wd):
            print("[run_study] %s: inputs changed since it was run; training again from scratch" % run["name"])
            shutil.rmtree(wd)
        os.makedirs(wd, exist_ok=True)
        env_path = os.path.join(wd, "env.yaml")
        atomic_write(env_path, "# written by scripts/run_study.py for run %s\n%s" % (run["name"], env_text))
        log = os.path.join(wd, "run.log")
        print("[run_study] %d/%d %s: %s (%d samples)" % (i + 1, len(runs), run["name"],
                                                      "resuming" if state == "partial" else "training",
                                                      run["samples"]), flush=True)
        t0 = time.time()
        commands = []
        if trained_samples(wd) < run["samples"]:
            cmd = [os.path.join(a.bin, "train_sac"), sac_path, "--env-config", env_path, "--seed", str(run["seed"]),
                   "--steps", str(run["samples"]), "--out", wd]
            if state != "partial":
                # nothing to resume (a run killed before its first checkpoint): train_sac refuses to
                # overwrite its metrics unless asked
                cmd.append("--no-resume")  # train_sac's older spelling of --restart: binaries of every age take it
            sh(cmd, log)
            commands.append(" ".join(cmd[0:1] + [os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd[1:]]))
        # train_sac stopped by a signal (SIGINT, SIGTERM) saves a checkpoint and exits 0: that run is
        # not finished, and neither evaluated nor recorded as done
        if trained_samples(wd) < run["samples"]:
            die("%s: train_sac stopped at %d of %d samples (interrupted?); run the study again to resume it "
                "from its checkpoint in %s" % (run["name"], trained_samples(wd), run["samples"], wd))
        t_train = time.time() - t0
        policy = os.path.join(wd, "policy_mlp.yaml")
        evals = evaluations(run, evaluation)
        commands += evaluate(a.bin, policy, env_path, evals, evaluation, wd, log)
        os.makedirs(art, exist_ok=True)
        for name in ["env.yaml", "policy_mlp.yaml", "metrics.csv", "provenance.yaml"] + [o for _, o, _ in evals] + \
                [t for _, _, t in evals]:
            src = os.path.join(wd, name)
            if os.path.exists(src):
                shutil.copy(src, os.path.join(art, name))
        record = {"run": run["name"], "hash": digest, "terrain": run["terrain"], "reward": run["reward"],
                  "reward_terms": run["reward_terms"], "seed": run["seed"], "samples": run["samples"],
                  "evaluation": evaluation, "study": os.path.relpath(path_of(a.study), ROOT),
                  "train_seconds_this_sitting": round(t_train, 1), "commands": commands,
                  "finished": time.strftime("%Y-%m-%d %H:%M:%S")}
        atomic_write(done_file, yaml.safe_dump(record, sort_keys=False))
        trained += 1
        with open(os.path.join(art, "evaluation.yaml")) as f:
            s = (yaml.safe_load(f) or {}).get("summary", {})
        print("[run_study] %s finished: falls %s, mean speed %.3f +- %.3f m/s -> %s" % (
            run["name"], s.get("falls"), s.get("mean_speed", {}).get("mean", float("nan")),
            s.get("mean_speed", {}).get("ci95", float("nan")), os.path.relpath(art, ROOT)), flush=True)


if __name__ == "__main__":
    main()
