#!/usr/bin/python3
"""The paper's pipeline in one command, as stages with declared inputs and outputs, at a named
budget preset (config/pipeline/{smoke,small,paper}.yaml):

  scripts/reproduce.py [--preset smoke|small|paper|FILE.yaml] [--out DIR] [--seeds 0,1,2]
                       [--set SECTION.KEY=VALUE ...] [--list] [--only STAGE] [--from STAGE]
                       [--to STAGE] [--force] [--bin DIR]

Stages, in order (each a function of its inputs; OUT defaults to results/pipeline/<preset>):
  gait        make_gait -> OUT/gait/walk.traj, and the imitation env config that uses it
  expert      train_sac (stage one, SAC imitation) per seed -> OUT/expert/s<seed>/
  expert_eval eval_imitation per seed (exit status 2, the bar missed, is recorded, not fatal)
  demos       roslaunch cassie_irl demonstrations.launch with one seed's expert -> expert.bag,
              stopped automatically once the recording has closed; read_demonstrations -> transitions
  ipmd        train_ipmd (stage two) per seed -> OUT/ipmd/s<seed>/ (policy and r_theta)
  irl_eval    eval_imitation of every IRL policy and of the demonstrating expert on the same
              episodes; the IRL/expert episodic r_I ratio per seed, mean and 95 % t-interval
  irl_bags    each seed's IRL agent walking in the graph (demonstrations.launch) -> a bag
  analysis    analyse_reward per seed (r_theta on its IRL agent's bag, as the README does) and
              the Spearman rank correlation of the feature rankings between seeds
  adaptation  a small stage-four study through scripts/run_study.py (r_h, r_h + r_theta, ...)
  report      scripts/make_report.py --pipeline OUT --out OUT/report (skipped when absent)

Each stage writes OUT/<stage>/STAGE.yaml: the sha256 of its input files, its resolved preset
section, its command lines, the sha256 of the binaries it ran (the executable and the project's
libraries it links), its outputs and wall time. A stage is skipped when the record matches and its
outputs exist; otherwise its old folder is moved aside (OUT/<stage>.superseded-<time>, nothing
is deleted) and it runs again, and the stages after it that consume its outputs run again because
their input hashes change. A stage interrupted (Ctrl-C, SIGTERM, SIGKILL) resumes when started
again with the same inputs: finished jobs are kept, the trainers resume from their checkpoints.
OUT/manifest.yaml, rewritten after every stage, is what the report generator reads.
Logs: OUT/<stage>/log.txt (the tools' stdout and stderr). Exit status: 0 done, 1 a stage failed
(the message names the stage, the command, the log and a fix), 130 interrupted.
"""
import argparse
import contextlib
import ctypes
import datetime
import fcntl
import glob
import hashlib
import math
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time

import yaml

from run_study import atomic_write, git_commit  # scripts/run_study.py, beside this file

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
STAGES = ["gait", "expert", "expert_eval", "demos", "ipmd", "irl_eval", "irl_bags", "analysis", "adaptation",
          "report"]
PRESET_KEYS = ["preset", "seeds", "rates"] + STAGES
RECORD = "STAGE.yaml"
TAG = "[reproduce]"


# ----------------------------------------------------------------------------------------------
# small helpers

class PipelineError(Exception):
    """a stage failed: names the stage, the command, the log and a hint"""

    def __init__(self, stage, what, command=None, log=None, hint=None):
        super().__init__(what)
        self.stage, self.what, self.command, self.log, self.hint = stage, what, command, log, hint


class Interrupted(Exception):
    pass


class NotReady(Exception):
    """a stage's inputs do not exist yet (an earlier stage has not run)"""


def say(msg):
    print("%s %s" % (TAG, msg), flush=True)


def rel(path):
    """a path relative to the repository root when inside it, else absolute"""
    if path is None:
        return None
    p = os.path.realpath(path) if os.path.exists(path) else os.path.abspath(path)
    r = os.path.relpath(p, ROOT)
    return p if r.startswith("..") else r


def path_of(p):
    return p if os.path.isabs(p) else os.path.join(ROOT, p)


def fmt_s(s):
    if s is None or s != s:
        return "?"
    s = int(round(s))
    if s >= 3600:
        return "%dh%02dm" % (s // 3600, (s % 3600) // 60)
    return "%dm%02ds" % (s // 60, s % 60)


def now_iso():
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")


def stamp():
    return datetime.datetime.now().strftime("%Y%m%dT%H%M%S")


def dump(data):
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=False, width=120)


def load_yaml(path, what="file"):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except FileNotFoundError:
        raise
    except yaml.YAMLError as e:
        raise PipelineError(None, "%s '%s' is not valid YAML: %s" % (what, path, e))


_hash_cache = {}


def sha256_file(path):
    st = os.stat(path)
    key = (os.path.realpath(path), st.st_size, st.st_mtime_ns)
    if key not in _hash_cache:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        _hash_cache[key] = h.hexdigest()
    return _hash_cache[key]


def sha256_text(text):
    return hashlib.sha256(text.encode()).hexdigest()


def child_setup(cpus=None):
    """the preexec of a child: it dies with the pipeline, and runs on its share of the CPUs (--jobs)"""
    def setup():
        set_pdeathsig()
        if cpus:
            with contextlib.suppress(OSError):
                os.sched_setaffinity(0, cpus)
    return setup


def cpu_groups(n):
    """the CPUs this process may use, dealt into n groups (one per parallel job); None each when there
    are fewer CPUs than jobs (then the kernel shares them out)"""
    cpus = sorted(os.sched_getaffinity(0))
    if n > len(cpus):
        return [None] * n
    return [cpus[i::n] for i in range(n)]


def set_pdeathsig():
    """children die with the pipeline: a trainer checkpoints on SIGTERM, roslaunch shuts its nodes down"""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def t975(df):
    """Student-t 0.975 quantile"""
    table = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
             2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
             2.045, 2.042]
    if df < 1:
        return float("nan")
    if df <= 30:
        return table[df - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df ** 2)


def mean_ci95(values):
    n = len(values)
    if n == 0:
        return None, None
    m = sum(values) / n
    if n < 2:
        return m, None
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, t975(n - 1) * sd / math.sqrt(n)


def spearman(a, b):
    """Spearman's rho of two rankings {name: rank} over their common names (average ranks for ties)"""
    names = sorted(set(a) & set(b))
    n = len(names)
    if n < 2:
        return None

    def ranks(vals):
        order = sorted(range(n), key=lambda i: vals[i])
        r = [0.0] * n
        i = 0
        while i < n:
            j = i
            while j + 1 < n and vals[order[j + 1]] == vals[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2.0 + 1
            i = j + 1
        return r

    ra, rb = ranks([a[x] for x in names]), ranks([b[x] for x in names])
    ma, mb = sum(ra) / n, sum(rb) / n
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    va, vb = sum((x - ma) ** 2 for x in ra), sum((y - mb) ** 2 for y in rb)
    return cov / math.sqrt(va * vb) if va > 0 and vb > 0 else None


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
        with open("/proc/meminfo") as f:
            kb = int(f.readline().split()[1])
    except (OSError, ValueError, IndexError):
        kb = 0
    return "%d CPUs, %s, %.0f GiB" % (os.cpu_count() or 0, model, kb / 1024.0 / 1024.0)


def tail(path, n=15):
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 64 * 1024))
            text = f.read().decode(errors="replace")
    except OSError:
        return []
    lines = [l.rstrip() for l in re.split(r"[\r\n]+", text) if l.strip()]
    return lines[-n:]


def free_port(lo=11500, hi=11999):
    start = lo + (os.getpid() * 7) % (hi - lo)
    for i in range(hi - lo):
        port = lo + (start - lo + i) % (hi - lo)
        with contextlib.closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                continue  # something listens there
        try:
            with contextlib.closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
                s.bind(("127.0.0.1", port))
            return port
        except OSError:
            continue
    raise PipelineError(None, "no free TCP port in %d-%d for a private ROS master" % (lo, hi))


# ----------------------------------------------------------------------------------------------
# presets

def set_dotted(d, dotted, value):
    keys = dotted.split(".")
    for k in keys[:-1]:
        if not isinstance(d.get(k), dict):
            d[k] = {}
        d = d[k]
    d[keys[-1]] = value


def load_preset(name, seeds=None, sets=()):
    path = name if (name.endswith(".yaml") or os.sep in name) else os.path.join(ROOT, "config/pipeline", name + ".yaml")
    if not os.path.exists(path_of(path)):
        names = sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(ROOT, "config/pipeline"))
                       if f.endswith(".yaml"))
        raise PipelineError(None, "preset '%s' not found (%s); the presets: %s, or a YAML file"
                            % (name, path, ", ".join(names)))
    p = load_yaml(path_of(path), "preset")
    unknown = sorted(set(p) - set(PRESET_KEYS))
    if unknown:
        raise PipelineError(None, "preset '%s': unknown key(s) %s; valid keys: %s"
                            % (path, ", ".join(unknown), ", ".join(PRESET_KEYS)))
    for s in sets:
        if "=" not in s:
            raise PipelineError(None, "--set '%s': write SECTION.KEY=VALUE (e.g. analysis.epochs=50)" % s)
        k, v = s.split("=", 1)
        if k.split(".")[0] not in PRESET_KEYS:
            raise PipelineError(None, "--set '%s': '%s' is no section of a preset; valid: %s"
                                % (s, k.split(".")[0], ", ".join(PRESET_KEYS)))
        set_dotted(p, k, yaml.safe_load(v))
    if seeds is not None:
        p["seeds"] = seeds
    p.setdefault("preset", os.path.splitext(os.path.basename(path))[0])
    if not p.get("seeds"):
        raise PipelineError(None, "preset '%s' lists no seeds" % path)
    p["seeds"] = [int(s) for s in p["seeds"]]
    if len(set(p["seeds"])) != len(p["seeds"]):
        raise PipelineError(None, "the seeds %s repeat one" % p["seeds"])
    for st in STAGES:
        p.setdefault(st, {})
    p.setdefault("rates", {})
    return p, path_of(path)


# ----------------------------------------------------------------------------------------------
# plans: what a stage reads, runs and writes

class Job:
    """one step of a stage: a command (cmd), a trainer (train), a roslaunch recording (launch) or a
    Python computation (py)"""

    def __init__(self, jid, kind, argv=None, ok_rc=(0,), out_dir=None, steps=0, func=None, launch=None,
                 progress_glob=None, tool=None):
        self.id, self.kind, self.argv, self.ok_rc = jid, kind, argv, tuple(ok_rc)
        self.out_dir, self.steps, self.func, self.launch = out_dir, steps, func, launch
        self.progress_glob, self.tool = progress_glob, tool


class Plan:
    def __init__(self, stage):
        self.stage = stage
        self.inputs = {}      # label -> file path
        self.config = {}      # the resolved preset section (and what was derived from it)
        self.binaries = []    # tool names (in --bin) or script paths
        self.files = {}       # files the stage writes before its jobs: path -> text (derived configs)
        self.jobs = []
        self.outputs = {}     # label -> path that must exist when the stage is done
        self.samples_total = 0
        self.rate_kind = None
        self.summary = None   # callable(ctx) -> the stage's manifest entry

    def commands(self):
        return [" ".join(shlex.quote(a) for a in j.argv) for j in self.jobs if j.argv]


class Ctx:
    def __init__(self, args, preset, preset_path):
        self.args, self.p, self.preset_path = args, preset, preset_path
        self.out = os.path.abspath(args.out or os.path.join(ROOT, "results/pipeline", preset["preset"]))
        self.bin = os.path.abspath(args.bin)
        self.ros_setup = os.path.abspath(args.ros_setup)
        self.seeds = preset["seeds"]
        self.started = now_iso()
        self.t0 = time.time()
        self.current = None       # the running child process
        self.children = set()     # the trainers running side by side (--jobs N)
        self.interrupted = False
        self._bin_hash = {}
        self.bin_info = {}        # tool -> sha256 of the executable, of each project library, combined
        self.rates = {}           # rate kind -> samples/s measured in this sitting

    def sdir(self, stage, *parts):
        return os.path.join(self.out, stage, *parts)

    def tool(self, name):
        return os.path.join(self.bin, name)

    def record(self, stage):
        try:
            return load_yaml(self.sdir(stage, RECORD), "stage record")
        except FileNotFoundError:
            return None
        except PipelineError:
            return {"status": "corrupt"}

    def binary_hash(self, name):
        """sha256 of the executable and of the project's shared libraries it links"""
        if name in self._bin_hash:
            return self._bin_hash[name]
        path = name if os.path.isabs(name) else self.tool(name)
        if not os.path.exists(path):
            return None
        exe = sha256_file(path)
        h = hashlib.sha256(exe.encode())
        info = {"sha256": exe, "libraries": {}}
        if os.access(path, os.X_OK) and not path.endswith(".py"):
            try:
                out = subprocess.run(["ldd", path], capture_output=True, text=True, timeout=20).stdout
            except (OSError, subprocess.SubprocessError):
                out = ""
            libs = sorted(set(m.group(1) for m in re.finditer(r"=>\s+(\S+)\s+\(", out)
                              if m.group(1).startswith((ROOT, os.path.dirname(self.bin), os.path.dirname(
                                  os.path.dirname(self.bin))))))
            for lib in libs:
                if os.path.exists(lib):
                    info["libraries"][os.path.basename(lib)] = sha256_file(lib)
                    h.update(("%s %s\n" % (os.path.basename(lib), sha256_file(lib))).encode())
        self._bin_hash[name] = h.hexdigest()
        info["with_libraries"] = self._bin_hash[name]
        self.bin_info[os.path.basename(name)] = info
        return self._bin_hash[name]


def need(path, stage_hint):
    if not os.path.exists(path):
        raise NotReady("%s does not exist (stage %s)" % (rel(path), stage_hint))
    return path


def derived_yaml(src, changes, header):
    """a copy of a config with some keys changed (nested dicts merged), as YAML text"""
    data = load_yaml(path_of(src), "config")

    def merge(d, c):
        for k, v in c.items():
            if isinstance(v, dict) and isinstance(d.get(k), dict):
                merge(d[k], v)
            else:
                d[k] = v

    merge(data, changes)
    return "# %s\n# derived from %s by scripts/reproduce.py\n%s" % (header, rel(path_of(src)), dump(data))


def env_deps(env_path):
    """the files an env config pulls in: its sim config and that one's model"""
    deps = {}
    try:
        env = load_yaml(env_path, "env config")
    except FileNotFoundError:
        return deps
    sim = env.get("sim_config")
    if sim and os.path.exists(path_of(sim)):
        deps["sim_config"] = path_of(sim)
        model = load_yaml(path_of(sim), "sim config").get("model_path")
        if model and os.path.exists(path_of(model)):
            deps["sim_model"] = path_of(model)
    return deps


def launch_deps():
    return {"launch_demonstrations": path_of("launch/demonstrations.launch"),
            "launch_graph": path_of("launch/graph.launch"),
            "sim_bridge_config": path_of("config/sim_bridge.yaml"),
            "policy_config": path_of("config/policy.yaml")}


def eval_of(path):
    try:
        return load_yaml(path, "evaluation")
    except FileNotFoundError:
        return {}


def plan_gait(c):
    s = c.p["gait"]
    pl = Plan("gait")
    params, env = path_of(s.get("params", "config/gait/walk.yaml")), path_of(s.get("env_config", "config/imitation.yaml"))
    model = path_of(s.get("model", "urdf/cassie.xml"))
    pl.inputs = {"params": need(params, "repository"), "model": need(model, "repository"),
                 "env_config": need(env, "repository")}
    pl.config = {"params": rel(params), "model": rel(model), "env_config": rel(env)}
    traj, env_out = c.sdir("gait", "walk.traj"), c.sdir("gait", "imitation.yaml")
    pl.binaries = ["make_gait"]
    pl.files[env_out] = derived_yaml(env, {"trajectory": rel(traj)},
                                     "the imitation MDP on the pipeline's reference trajectory")
    pl.jobs = [Job("make_gait", "cmd", [c.tool("make_gait"), params, "--model", model, "--out", traj], tool="make_gait")]
    pl.outputs = {"trajectory": traj, "env_config": env_out}
    pl.summary = lambda: {"trajectory": rel(traj), "env_config": rel(env_out)}
    return pl


def gait_outputs(c):
    return need(c.sdir("gait", "walk.traj"), "gait"), need(c.sdir("gait", "imitation.yaml"), "gait")


def learner_changes(section):
    return {"learner": dict(section.get("learner") or {})}


def plan_train(c, stage, tool, default_config, extra_inputs, seed_keys, demos=None):
    s = c.p[stage]
    pl = Plan(stage)
    traj, env = gait_outputs(c)
    cfg_src = path_of(s.get("config", default_config))
    samples = int(float(s["samples"])) if "samples" in s else None
    if not samples:
        raise PipelineError(stage, "the preset's %s section needs 'samples' (per seed)" % stage)
    pl.inputs = {"config": need(cfg_src, "repository"), "trajectory": traj, "env_config": env}
    pl.inputs.update(env_deps(env))
    pl.inputs.update(extra_inputs)
    pl.config = {"config": rel(cfg_src), "samples": samples, "seeds": c.seeds, "learner": s.get("learner") or {}}
    pl.binaries = [tool]
    pl.samples_total = samples * len(c.seeds)
    pl.rate_kind = tool
    for seed in c.seeds:
        run = c.sdir(stage, "s%d" % seed)
        changes = learner_changes(s)
        changes["env_config"] = rel(env)
        if seed_keys:  # train_ipmd has no --seed: the seed goes into the config
            changes.setdefault("learner", {})["seed"] = seed
            for k in seed_keys:
                changes[k] = {"seed": seed}
        cfg = c.sdir(stage, "configs", "s%d.yaml" % seed) if seed_keys else c.sdir(stage, "configs", "train.yaml")
        pl.files[cfg] = derived_yaml(cfg_src, changes, "%s of the pipeline's %s stage" % (tool, stage))
        argv = [c.tool(tool), cfg, "--steps", str(samples), "--out", run]
        if demos:
            argv += ["--demos", demos]
        if not seed_keys:
            argv += ["--env-config", env, "--seed", str(seed)]
        pl.jobs.append(Job("train_s%d" % seed, "train", argv, out_dir=run, steps=samples, tool=tool))
        pl.outputs["s%d_policy" % seed] = os.path.join(run, "policy_mlp.yaml")
        pl.outputs["s%d_metrics" % seed] = os.path.join(run, "metrics.csv")
        pl.outputs["s%d_provenance" % seed] = os.path.join(run, "provenance.yaml")
        if stage == "ipmd":
            pl.outputs["s%d_reward" % seed] = os.path.join(run, "reward_mlp.yaml")

    def summary():
        seeds = {}
        for seed in c.seeds:
            run = c.sdir(stage, "s%d" % seed)
            prov = eval_of(os.path.join(run, "provenance.yaml"))
            e = {"policy": rel(os.path.join(run, "policy_mlp.yaml"))}
            if stage == "ipmd":
                e["reward"] = rel(os.path.join(run, "reward_mlp.yaml"))
            e.update({"metrics": rel(os.path.join(run, "metrics.csv")), "eval": None, "run_dir": rel(run),
                      "provenance": rel(os.path.join(run, "provenance.yaml")), "samples": prov.get("samples"),
                      "train_wall_seconds": prov.get("wall_seconds_total")})
            seeds[str(seed)] = e
        return {"samples": samples, "samples_total": samples * len(c.seeds), "seeds": seeds}

    pl.summary = summary
    return pl


def plan_expert(c):
    return plan_train(c, "expert", "train_sac", "config/sac_imitation.yaml", {}, None)


def plan_ipmd(c):
    demos = need(c.sdir("demos", "expert_transitions.bin"), "demos")
    return plan_train(c, "ipmd", "train_ipmd", "config/ipmd_cassie.yaml", {"demos": demos}, ["sac", "ipmd"],
                      demos=demos)


def plan_eval(c, stage, policies, env, episodes, seed, extra=None):
    """eval_imitation of each policy; exit status 2 (the bar missed) is a result, not a failure"""
    pl = Plan(stage)
    pl.binaries = ["eval_imitation"]
    for label, policy in list(policies.items()) + list((extra or {}).items()):
        out = c.sdir(stage, "%s.yaml" % label)
        pl.jobs.append(Job("eval_%s" % label, "cmd", [c.tool("eval_imitation"), policy, "--env", env, "--episodes",
                                                       str(episodes), "--seed", str(seed), "--out", out],
                           ok_rc=(0, 2), tool="eval_imitation"))
        pl.outputs["eval_%s" % label] = out
    return pl


def plan_expert_eval(c):
    s = c.p["expert_eval"]
    traj, env = gait_outputs(c)
    policies = {"s%d" % seed: need(c.sdir("expert", "s%d" % seed, "policy_mlp.yaml"), "expert") for seed in c.seeds}
    episodes, eseed = int(s.get("episodes", 10)), int(s.get("seed", 20000))
    pl = plan_eval(c, "expert_eval", policies, env, episodes, eseed)
    pl.inputs = dict(("policy_" + k, v) for k, v in policies.items())
    pl.inputs.update({"env_config": env, "trajectory": traj})
    pl.inputs.update(env_deps(env))
    pl.config = {"episodes": episodes, "seed": eseed, "seeds": c.seeds}

    def summary():
        seeds = {}
        for seed in c.seeds:
            path = c.sdir("expert_eval", "s%d.yaml" % seed)
            e = eval_of(path)
            seeds[str(seed)] = {"eval": rel(path), "meets_bar": e.get("meets_bar"), "falls": e.get("falls"),
                                "mean_step_reward": e.get("mean_step_reward"),
                                "mean_episodic_return": e.get("mean_episodic_return"),
                                "forward_speed": e.get("forward_speed")}
        met = [s_ for s_, v in seeds.items() if v["meets_bar"]]
        return {"episodes": episodes, "seeds": seeds, "bar_met": len(met), "bar_missed": len(seeds) - len(met)}

    pl.summary = summary
    return pl


def choose_seed(c, choice, scores, what):
    """'best' -> the seed with the highest score (scores: seed -> (tier, value)); else the seed named"""
    if choice in (None, "best"):
        ranked = sorted(scores.items(), key=lambda kv: (kv[1][0], kv[1][1], -kv[0]), reverse=True)
        return ranked[0][0]
    seed = int(choice)
    if seed not in c.seeds:
        raise PipelineError(what, "%s: seed %d is not one of the seeds %s" % (what, seed, c.seeds))
    return seed


def demonstrator(c):
    """the expert seed whose policy records the demonstrations"""
    scores = {}
    for seed in c.seeds:
        e = eval_of(need(c.sdir("expert_eval", "s%d.yaml" % seed), "expert_eval"))
        scores[seed] = (1 if e.get("meets_bar") else 0, float(e.get("mean_step_reward") or 0.0))
    return choose_seed(c, c.p["demos"].get("expert_seed", "best"), scores, "demos")


def launch_job(c, stage, name, policy, traj, episodes, steps, timeout):
    bag = c.sdir(stage, name + ".bag")
    wrapper = c.sdir(stage, name + ".launch")
    return bag, wrapper, Job("record_" + name, "launch", launch={
        "bag": bag, "wrapper": wrapper, "policy": policy, "trajectory": traj, "episodes": episodes,
        "episode_steps": steps, "timeout": timeout, "ros_home": c.sdir(stage, "ros_home")})


def wrapper_launch(bag, policy, traj, episodes, steps):
    # the policy node reads its reference from config/policy.yaml's `trajectory`; the parameter set
    # after the include replaces it, so sim_bridge, the policy and the reader share the pipeline's
    return """<?xml version="1.0"?>
<!-- written by scripts/reproduce.py: demonstrations.launch on the pipeline's reference trajectory -->
<launch>
  <include file="$(find cassie_irl)/launch/demonstrations.launch">
    <arg name="bag" value="%s"/>
    <arg name="policy_file" value="%s"/>
    <arg name="episodes" value="%d"/>
    <arg name="episode_steps" value="%d"/>
    <arg name="trajectory" value="%s"/>
  </include>
  <param name="/cassie/policy/trajectory" value="%s"/>
</launch>
""" % (bag, policy, episodes, steps, traj, traj)


def plan_demos(c):
    s = c.p["demos"]
    traj, env = gait_outputs(c)
    seed = demonstrator(c)
    policy = need(c.sdir("expert", "s%d" % seed, "policy_mlp.yaml"), "expert")
    episodes, steps = int(s.get("episodes", 10)), int(s.get("episode_steps", 400))
    timeout = float(s.get("timeout_s", 60 + 0.05 * episodes * (steps + 1)))
    action_scale = float(load_yaml(env, "env config").get("action_scale", 0.25))
    pl = Plan("demos")
    pl.inputs = {"policy": policy, "trajectory": traj, "env_config": env,
                 "expert_eval": c.sdir("expert_eval", "s%d.yaml" % seed)}
    pl.inputs.update(launch_deps())
    pl.inputs.update(env_deps(env))
    pl.config = {"expert_seed": seed, "expert_seed_choice": s.get("expert_seed", "best"), "episodes": episodes,
                 "episode_steps": steps, "timeout_s": timeout, "action_scale": action_scale}
    pl.binaries = ["sim_bridge", "policy", "read_demonstrations"]
    bag, wrapper, job = launch_job(c, "demos", "expert", policy, traj, episodes, steps, timeout)
    pl.files[wrapper] = wrapper_launch(bag, policy, traj, episodes, steps)
    trans = c.sdir("demos", "expert_transitions.bin")
    pl.jobs = [job, Job("read_demonstrations", "cmd",
                        [c.tool("read_demonstrations"), bag, "--trajectory", traj, "--action-scale",
                         repr(action_scale), "--out", trans], tool="read_demonstrations")]
    pl.outputs = {"bag": bag, "transitions": trans}

    def summary():
        info = {}
        for line in reversed(tail(c.sdir("demos", "log.txt"), 200)):
            m = re.search(r"(\d+) transitions over (\d+) episodes .*?(\d+) end in a fall", line)
            if m:
                info = {"transitions_count": int(m.group(1)), "episodes_read": int(m.group(2)),
                        "falls": int(m.group(3))}
                break
        d = {"expert_seed": seed, "policy": rel(policy), "bag": rel(bag), "transitions": rel(trans),
             "episodes": episodes, "episode_steps": steps}
        d.update(info)
        return d

    pl.summary = summary
    return pl


def plan_irl_eval(c):
    s = c.p["irl_eval"]
    traj, env = gait_outputs(c)
    drec = c.record("demos") or {}
    if drec.get("status") != "done":
        raise NotReady("the demos stage has not finished")
    dseed = int(drec["config"]["expert_seed"])
    expert = need(c.sdir("expert", "s%d" % dseed, "policy_mlp.yaml"), "expert")
    policies = {"s%d" % seed: need(c.sdir("ipmd", "s%d" % seed, "policy_mlp.yaml"), "ipmd") for seed in c.seeds}
    episodes, eseed = int(s.get("episodes", 10)), int(s.get("seed", 20000))
    pl = plan_eval(c, "irl_eval", policies, env, episodes, eseed, extra={"expert": expert})
    pl.inputs = dict(("policy_" + k, v) for k, v in policies.items())
    pl.inputs.update({"expert_policy": expert, "env_config": env, "trajectory": traj})
    pl.inputs.update(env_deps(env))
    pl.config = {"episodes": episodes, "seed": eseed, "seeds": c.seeds, "expert_seed": dseed}
    ratio_path = c.sdir("irl_eval", "ratio.yaml")

    def ratio():
        ex = eval_of(c.sdir("irl_eval", "expert.yaml"))
        ref = ex.get("mean_episodic_return")
        if not ref:
            raise PipelineError("irl_eval", "the expert's evaluation %s has no mean_episodic_return"
                                % rel(c.sdir("irl_eval", "expert.yaml")))
        per = {}
        for seed in c.seeds:
            e = eval_of(c.sdir("irl_eval", "s%d.yaml" % seed))
            per[str(seed)] = float(e["mean_episodic_return"]) / float(ref)
        m, ci = mean_ci95(list(per.values()))
        atomic_write(ratio_path, "# IRL agent / expert episodic r_I (eval_imitation, the same %d episodes, seed %d)\n%s"
                     % (episodes, eseed, dump({"expert_seed": dseed, "expert_episodic_return": float(ref),
                                               "per_seed": per, "mean": m, "ci95": ci, "n": len(per),
                                               "interval": "mean +- ci95: Student-t 95 % over the seeds"})))

    pl.jobs.append(Job("ratio", "py", func=ratio))
    pl.outputs["ratio"] = ratio_path

    def summary():
        r = eval_of(ratio_path)
        seeds = {}
        for seed in c.seeds:
            e = eval_of(c.sdir("irl_eval", "s%d.yaml" % seed))
            seeds[str(seed)] = {"eval": rel(c.sdir("irl_eval", "s%d.yaml" % seed)), "meets_bar": e.get("meets_bar"),
                                "mean_episodic_return": e.get("mean_episodic_return"),
                                "mean_step_reward": e.get("mean_step_reward")}
        return {"episodes": episodes, "expert_seed": dseed, "expert_eval": rel(c.sdir("irl_eval", "expert.yaml")),
                "ratio": {"per_seed": r.get("per_seed"), "mean": r.get("mean"), "ci95": r.get("ci95")},
                "ratio_file": rel(ratio_path), "seeds": seeds}

    pl.summary = summary
    return pl


def plan_irl_bags(c):
    s = c.p["irl_bags"]
    traj, env = gait_outputs(c)
    episodes, steps = int(s.get("episodes", 3)), int(s.get("episode_steps", 400))
    timeout = float(s.get("timeout_s", 60 + 0.05 * episodes * (steps + 1)))
    pl = Plan("irl_bags")
    pl.inputs = {"trajectory": traj, "env_config": env}
    pl.inputs.update(launch_deps())
    pl.inputs.update(env_deps(env))
    pl.config = {"episodes": episodes, "episode_steps": steps, "timeout_s": timeout, "seeds": c.seeds}
    pl.binaries = ["sim_bridge", "policy"]
    for seed in c.seeds:
        policy = need(c.sdir("ipmd", "s%d" % seed, "policy_mlp.yaml"), "ipmd")
        pl.inputs["policy_s%d" % seed] = policy
        bag, wrapper, job = launch_job(c, "irl_bags", "s%d" % seed, policy, traj, episodes, steps, timeout)
        pl.files[wrapper] = wrapper_launch(bag, policy, traj, episodes, steps)
        pl.jobs.append(job)
        pl.outputs["bag_s%d" % seed] = bag
    pl.summary = lambda: {"episodes": episodes, "episode_steps": steps,
                          "seeds": {str(sd): {"bag": rel(c.sdir("irl_bags", "s%d.bag" % sd))} for sd in c.seeds}}
    return pl


def read_ranking(path):
    levels = {}
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            row = dict(zip(header, line.strip().split(",")))
            if row.get("level") and row.get("name"):
                levels.setdefault(row["level"], {})[row["name"]] = int(row["rank"])
    return levels


def plan_analysis(c):
    s = dict(c.p["analysis"])
    traj, env = gait_outputs(c)
    pl = Plan("analysis")
    pl.inputs = {"trajectory": traj, "env_config": env}
    pl.config = {"seeds": c.seeds}
    pl.config.update(s)
    pl.binaries = ["analyse_reward"]
    opts = []
    for key, opt in (("epochs", "--epochs"), ("baseline", "--baseline"), ("mixer", "--mixer"),
                     ("ig_steps", "--ig-steps"), ("ig_method", "--ig-method"), ("holdout", "--holdout"),
                     ("holdout_episodes", "--holdout-episodes"), ("batch", "--batch"), ("lr", "--lr"),
                     ("groups", "--groups"), ("seed", "--seed"), ("threads", "--threads")):
        if key in s:
            opts += [opt, str(s.pop(key))]
    if s:
        raise PipelineError("analysis", "the preset's analysis section has unknown key(s): %s" % ", ".join(sorted(s)))
    for seed in c.seeds:
        bag = need(c.sdir("irl_bags", "s%d.bag" % seed), "irl_bags")
        reward = need(c.sdir("ipmd", "s%d" % seed, "reward_mlp.yaml"), "ipmd")
        pl.inputs["bag_s%d" % seed], pl.inputs["reward_s%d" % seed] = bag, reward
        out = c.sdir("analysis", "s%d" % seed)
        pl.jobs.append(Job("analyse_s%d" % seed, "cmd",
                           [c.tool("analyse_reward"), bag, "--reward", reward, "--trajectory", traj, "--env", env,
                            "--out", out] + opts, tool="analyse_reward"))
        pl.outputs["ranking_s%d" % seed] = os.path.join(out, "ranking.csv")
        pl.outputs["summary_s%d" % seed] = os.path.join(out, "summary.yaml")
    corr_path = c.sdir("analysis", "rank_correlation.yaml")

    def correlate():
        rankings = {seed: read_ranking(c.sdir("analysis", "s%d" % seed, "ranking.csv")) for seed in c.seeds}
        levels = {}
        for level in sorted(set().union(*[set(r) for r in rankings.values()])):
            pairs = {}
            for i, a in enumerate(c.seeds):
                for b in c.seeds[i + 1:]:
                    rho = spearman(rankings[a].get(level, {}), rankings[b].get(level, {}))
                    pairs["%d-%d" % (a, b)] = rho
            vals = [v for v in pairs.values() if v is not None]
            m, ci = mean_ci95(vals)
            names = set().union(*[set(r.get(level, {})) for r in rankings.values()])
            top = {str(sd): sorted(rankings[sd].get(level, {}), key=lambda n: rankings[sd][level][n])[:5]
                   for sd in c.seeds}
            levels[level] = {"features": len(names), "pairs": pairs, "mean": m, "ci95": ci,
                             "min": min(vals) if vals else None, "top5": top}
        atomic_write(corr_path, "# Spearman rank correlation of the feature rankings (analyse_reward ranking.csv, "
                                "by mean |Integrated Gradients attribution|) between the seeds' r_theta\n%s"
                     % dump({"seeds": c.seeds, "levels": levels}))

    pl.jobs.append(Job("rank_correlation", "py", func=correlate))
    pl.outputs["rank_correlation"] = corr_path

    def summary():
        corr = eval_of(corr_path)
        return {"seeds": {str(sd): {"dir": rel(c.sdir("analysis", "s%d" % sd)),
                                    "ranking": rel(c.sdir("analysis", "s%d" % sd, "ranking.csv")),
                                    "summary": rel(c.sdir("analysis", "s%d" % sd, "summary.yaml")),
                                    "bag": rel(c.sdir("irl_bags", "s%d.bag" % sd))} for sd in c.seeds},
                "rank_correlation": rel(corr_path),
                "rank_correlation_mean": {lv: v.get("mean") for lv, v in (corr.get("levels") or {}).items()}}

    pl.summary = summary
    return pl


ADAPTATION_REWARDS = {
    "hand": {"hand": {"weight": 1.0}},
    "hand_learned": {"hand": {"weight": 1.0}, "learned": {"weight": None}},
    "hand_reg": {"hand": {"weight": 1.0}, "regulariser": {"weight": 1.0, "form": "paper"}},
    "hand_learned_reg": {"hand": {"weight": 1.0}, "learned": {"weight": None},
                         "regulariser": {"weight": 1.0, "form": "paper"}},
}


def plan_adaptation(c):
    s = c.p["adaptation"]
    traj, _ = gait_outputs(c)
    ratio = eval_of(need(c.sdir("irl_eval", "ratio.yaml"), "irl_eval"))
    scores = {seed: (1, float((ratio.get("per_seed") or {}).get(str(seed), 0.0))) for seed in c.seeds}
    rseed = choose_seed(c, s.get("reward_seed", "best"), scores, "adaptation")
    reward = need(c.sdir("ipmd", "s%d" % rseed, "reward_mlp.yaml"), "ipmd")
    cfg_src, env_src = path_of(s.get("config", "config/adaptation/sac_adaptation.yaml")), \
        path_of(s.get("env_config", "config/adaptation/base.yaml"))
    samples = int(float(s.get("samples", 0)))
    runs = s.get("runs") or []
    if not samples or not runs:
        raise PipelineError("adaptation", "the preset's adaptation section needs 'samples' and 'runs'")
    weight = float(s.get("learned_weight", 0.02))
    rewards = {}
    for r in runs:
        name = r.get("reward")
        if name not in ADAPTATION_REWARDS:
            raise PipelineError("adaptation", "adaptation run reward '%s' is not one of %s"
                                % (name, ", ".join(ADAPTATION_REWARDS)))
        terms = yaml.safe_load(yaml.safe_dump(ADAPTATION_REWARDS[name]))
        if "learned" in terms:
            terms["learned"] = {"weight": weight, "file": rel(reward)}
        rewards[name] = terms
    study_dir = c.sdir("adaptation")
    sac_cfg, env_cfg, study = (os.path.join(study_dir, n) for n in ("sac_adaptation.yaml", "base.yaml", "study.yaml"))
    evaluation = {"episodes": 10, "first_map": 0, "extra_terrains": []}
    evaluation.update(s.get("evaluation") or {})
    pl = Plan("adaptation")
    pl.inputs = {"config": need(cfg_src, "repository"), "env_config": need(env_src, "repository"),
                 "trajectory": traj, "reward": reward}
    pl.inputs.update(env_deps(env_src))
    pl.config = {"config": rel(cfg_src), "env_config": rel(env_src), "samples": samples, "runs": runs,
                 "reward_seed": rseed, "reward_seed_choice": s.get("reward_seed", "best"), "learned_weight": weight,
                 "evaluation": evaluation, "learner": s.get("learner") or {}}
    pl.binaries = ["train_sac", "eval_adaptation", path_of("scripts/run_study.py")]
    pl.files[sac_cfg] = derived_yaml(cfg_src, dict(learner_changes(s), env_config=rel(env_cfg)),
                                     "train_sac of the pipeline's adaptation stage")
    pl.files[env_cfg] = derived_yaml(env_src, {"trajectory": rel(traj)},
                                     "the adaptation MDP on the pipeline's reference trajectory")
    pl.files[study] = "# the pipeline's adaptation study (scripts/reproduce.py); run by scripts/run_study.py\n" + dump({
        "artefacts": rel(os.path.join(study_dir, "artefacts")), "work": rel(os.path.join(study_dir, "work")),
        "sac_config": rel(sac_cfg), "env_config": rel(env_cfg), "samples": samples, "evaluation": evaluation,
        "rewards": rewards, "runs": runs})
    names = []
    for r in runs:
        for seed in r["seeds"]:
            names.append(("%s-%s-s%d" % (r["terrain"], r["reward"], int(seed)), r, int(seed)))
    pl.samples_total = samples * len(names)
    pl.rate_kind = "adaptation"
    pl.jobs = [Job("run_study", "cmd", [sys.executable, path_of("scripts/run_study.py"), study, "--bin", c.bin],
                   progress_glob=os.path.join(study_dir, "work", "*", "run.log"), tool="run_study.py")]
    for name, _, _ in names:
        pl.outputs["run_" + name] = os.path.join(study_dir, "artefacts", name, "run.yaml")

    def summary():
        out = []
        for name, r, seed in names:
            art = os.path.join(study_dir, "artefacts", name)
            ev = eval_of(os.path.join(art, "evaluation.yaml")).get("summary") or {}
            ms = ev.get("mean_speed") or {}
            out.append({"name": name, "terrain": r["terrain"], "reward": r["reward"], "seed": seed, "samples": samples,
                        "dir": rel(art), "policy": rel(os.path.join(art, "policy_mlp.yaml")),
                        "metrics": rel(os.path.join(art, "metrics.csv")),
                        "evaluation": rel(os.path.join(art, "evaluation.yaml")),
                        "falls": ev.get("falls"), "mean_speed": ms.get("mean"), "mean_speed_ci95": ms.get("ci95")})
        return {"dir": rel(study_dir), "study": rel(study), "reward_seed": rseed, "samples": samples, "runs": out}

    pl.summary = summary
    return pl


def plan_report(c):
    script = path_of("scripts/make_report.py")
    pl = Plan("report")
    if not os.path.exists(script):
        pl.missing_tool = script
        return pl
    pl.missing_tool = None
    for st in STAGES[:-1]:
        rec = c.record(st) or {}
        if rec.get("status") != "done":
            raise NotReady("stage %s has not finished" % st)
        for label, path in (rec.get("outputs") or {}).items():
            if os.path.isfile(path_of(path)):
                pl.inputs["%s.%s" % (st, label)] = path_of(path)
    pl.binaries = [script]
    out = c.sdir("report")  # make_report writes report.md, report.html, figures/ beside the stage record
    pl.config = {"script": rel(script)}
    pl.jobs = [Job("make_report", "cmd", [sys.executable, script, "--pipeline", c.out, "--out", out],
                   tool="make_report.py")]
    pl.outputs = {"report_md": os.path.join(out, "report.md"), "report_html": os.path.join(out, "report.html")}
    pl.summary = lambda: {"dir": rel(out)}
    return pl


PLANNERS = {"gait": plan_gait, "expert": plan_expert, "expert_eval": plan_expert_eval, "demos": plan_demos,
            "ipmd": plan_ipmd, "irl_eval": plan_irl_eval, "irl_bags": plan_irl_bags, "analysis": plan_analysis,
            "adaptation": plan_adaptation, "report": plan_report}


# ----------------------------------------------------------------------------------------------
# keys, records, states

def stage_key(c, pl):
    inputs = {k: sha256_file(v) for k, v in sorted(pl.inputs.items())}
    binaries = {}
    for b in pl.binaries:
        h = c.binary_hash(b)
        if h is None:
            raise PipelineError(pl.stage, "%s not found%s" % (b if os.path.isabs(b) else os.path.join(c.bin, b), ""),
                                hint="build first (scripts/build.sh) or pass --bin DIR")
        binaries[os.path.basename(b)] = h
    files = {rel(p): sha256_text(t) for p, t in sorted(pl.files.items())}
    blob = dump({"stage": pl.stage, "config": pl.config, "inputs": inputs, "binaries": binaries, "files": files,
                 "commands": [" ".join(j.argv) if j.argv else "python:" + j.id for j in pl.jobs]})
    return sha256_text(blob), inputs, binaries, files


def what_changed(c, rec, pl, inputs, binaries, files):
    """the parts of a stage's key that differ from its record, for --list and the console"""
    out = []
    old_in = {k: (v or {}).get("sha256") for k, v in (rec.get("inputs") or {}).items()}
    d = sorted(k for k in set(old_in) | set(inputs) if old_in.get(k) != inputs.get(k))
    if d:
        out.append("inputs " + ", ".join(d))
    old_bin = {k: (v or {}).get("with_libraries") for k, v in (rec.get("binaries") or {}).items()}
    d = sorted(k for k in set(old_bin) | set(binaries) if old_bin.get(k) != binaries.get(k))
    if d:
        out.append("binaries " + ", ".join(d) + " (rebuilt)")
    if dump(rec.get("config")) != dump(pl.config):
        out.append("preset section")
    if (rec.get("files") or {}) != files:
        out.append("derived configs")
    if (rec.get("commands") or []) != pl.commands():
        out.append("commands")
    return ", ".join(out) or "its key"


def state_of(c, stage, pl):
    """done | partial | stale | missing, and a note"""
    rec = c.record(stage)
    if rec is None:
        return "missing", "never run"
    if rec.get("status") == "corrupt":
        return "stale", "its record is unreadable"
    key, inputs, binaries, files = stage_key(c, pl)
    if rec.get("key") != key:
        return "stale", "changed since it ran: " + what_changed(c, rec, pl, inputs, binaries, files)
    if rec.get("status") == "running":
        return "partial", "interrupted: resumes (%d of %d jobs done)" % (len(rec.get("jobs_done") or []), len(pl.jobs))
    missing = [p for p in (rec.get("outputs") or {}).values() if not os.path.exists(path_of(p))]
    if missing:
        return "stale", "output missing: %s" % missing[0]
    return "done", "%s, finished %s" % (fmt_s(rec.get("wall_seconds")), rec.get("finished", "?"))


def move_aside(path):
    if not os.path.exists(path):
        return None
    dst = "%s.superseded-%s" % (path, stamp())
    n = 1
    while os.path.exists(dst):
        n += 1
        dst = "%s.superseded-%s-%d" % (path, stamp(), n)
    os.rename(path, dst)
    return dst


def write_record(c, stage, rec):
    atomic_write(c.sdir(stage, RECORD), "# scripts/reproduce.py stage record: the stage is skipped while this "
                                         "matches its inputs\n" + dump(rec))


def write_manifest(c):
    commit, dirty = git_commit()
    m = {"pipeline": {"preset": c.p["preset"], "commit": commit, "dirty": dirty, "machine": machine(),
                      "started": c.started, "out": rel(c.out), "preset_file": rel(c.preset_path),
                      "seeds": c.seeds, "written": now_iso()},
         "stages": {}, "states": {}}
    recs = {st: c.record(st) for st in STAGES}
    for st in STAGES:
        rec = recs[st]
        if not rec or rec.get("status") != "done":
            m["states"][st] = "missing" if not rec else "incomplete"
            continue
        m["states"][st] = "done"
        entry = {"wall_seconds": rec.get("wall_seconds")}
        entry.update(rec.get("manifest") or {})
        m["stages"][st] = entry
    # the evaluations belong beside the policies they evaluate
    if "expert" in m["stages"] and "expert_eval" in m["stages"]:
        for sd, e in m["stages"]["expert"]["seeds"].items():
            ev = m["stages"]["expert_eval"]["seeds"].get(sd) or {}
            e["eval"], e["meets_bar"] = ev.get("eval"), ev.get("meets_bar")
    if "ipmd" in m["stages"] and "irl_eval" in m["stages"]:
        for sd, e in m["stages"]["ipmd"]["seeds"].items():
            ev = m["stages"]["irl_eval"]["seeds"].get(sd) or {}
            e["eval"], e["meets_bar"] = ev.get("eval"), ev.get("meets_bar")
    rep = recs.get("report")
    if rep and rep.get("status") == "skipped":
        m["states"]["report"] = "skipped: " + rep.get("reason", "")
    atomic_write(os.path.join(c.out, "manifest.yaml"),
                 "# scripts/reproduce.py: the pipeline's results, the interface scripts/make_report.py reads\n"
                 + dump(m))


# ----------------------------------------------------------------------------------------------
# running jobs

def previous_wall(c, stage):
    """wall seconds of this stage's last complete run here (also a superseded one), for an ETA"""
    best = None
    for path in [c.sdir(stage, RECORD)] + sorted(glob.glob(c.sdir(stage) + ".superseded-*/" + RECORD), reverse=True):
        try:
            rec = load_yaml(path)
        except (FileNotFoundError, PipelineError):
            continue
        if rec.get("status") == "done" and rec.get("wall_seconds"):
            best = (float(rec["wall_seconds"]), rec.get("samples_total") or 0)
            break
    return best


def estimate(c, stage, pl):
    """seconds a stage will take, before it starts: its samples at the rate seen or preset, or its last run"""
    prev = previous_wall(c, stage)
    if pl is not None and pl.samples_total:
        rate = c.rates.get(pl.rate_kind) or float(c.p["rates"].get(pl.rate_kind, 100))
        if prev and prev[1]:
            rate = c.rates.get(pl.rate_kind) or prev[1] / prev[0]
        return pl.samples_total / rate + 10 * len(pl.jobs)
    if prev:
        return prev[0]
    return None


PROGRESS = re.compile(r"(\d+)/(\d+)\s+(\d+(?:\.\d+)?) samples/s")


def progress_of(path, offset=0):
    """(done, total) samples of the last progress line of a trainer's log from offset"""
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(offset, size - 8192))
            text = f.read().decode(errors="replace")
    except OSError:
        return None
    ms = PROGRESS.findall(text)
    if not ms:
        return None
    return int(ms[-1][0]), int(ms[-1][1])


class Runner:
    def __init__(self, c):
        self.c = c

    # one child process, its output appended to the stage log; polls for progress and interrupts
    def spawn(self, stage, argv, log, env=None, what=None, cpus=None):
        tool = os.path.basename(argv[0]) if not argv[0].endswith("python3") else os.path.basename(argv[1])
        for attempt in range(6):
            try:
                with open(log, "a") as lf:
                    lf.write("\n$ %s\n# %s\n" % (" ".join(shlex.quote(a) for a in argv), now_iso()))
                    lf.flush()
                    proc = subprocess.Popen(argv, stdout=lf, stderr=subprocess.STDOUT, cwd=ROOT, env=env,
                                            preexec_fn=child_setup(cpus))
                return proc
            except OSError as e:
                # a binary being rebuilt: missing, busy or half-written for a few seconds
                if attempt == 5:
                    raise PipelineError(stage, "cannot start %s: %s" % (tool, e), command=argv, log=log,
                                        hint="build first (scripts/build.sh) or pass --bin DIR")
                say("%s: cannot start %s (%s); retrying in 10 s" % (stage, tool, e.strerror or e))
                time.sleep(10)

    def wait(self, stage, proc, tick=None):
        """waits for a child, calling tick() about every second; forwards an interrupt and waits
        for the child to end (a trainer writes its checkpoint)"""
        self.c.current = proc
        try:
            while True:
                try:
                    rc = proc.wait(timeout=1.0)
                    return rc
                except subprocess.TimeoutExpired:
                    pass
                if self.c.interrupted:
                    raise KeyboardInterrupt
                if tick:
                    tick()
        except KeyboardInterrupt:
            self.c.interrupted = True
            say("%s: interrupted; waiting for %s to stop (a trainer writes a checkpoint)" % (stage, proc.args[0]))
            with contextlib.suppress(ProcessLookupError):
                proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=120)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            raise Interrupted()
        finally:
            self.c.current = None

    def run_cmd(self, stage, job, log, tick):
        crashes = 0
        while True:
            t = time.time()
            offset = os.path.getsize(log) if os.path.exists(log) else 0
            proc = self.spawn(stage, job.argv, log)
            rc = self.wait(stage, proc, tick)
            if rc in job.ok_rc:
                return rc
            why = rebuild_crash(time.time() - t, rc, log, offset)
            if why and crashes < 8:
                # a binary or its library replaced under it by a rebuild: try again once it settled
                crashes += 1
                say("%s: %s failed at start (%s); retrying in 15 s (a rebuild in progress?)" % (stage, job.tool, why))
                time.sleep(15)
                continue
            raise PipelineError(stage, "%s exited with status %s" % (job.tool, rc if rc >= 0 else "signal %d" % -rc),
                                command=job.argv, log=log, hint=hint_for(job.tool, rc, log))

    @staticmethod
    def train_finished(job):
        try:
            return int(eval_of(os.path.join(job.out_dir, "provenance.yaml")).get("samples", 0)) >= job.steps and \
                os.path.exists(os.path.join(job.out_dir, "policy_mlp.yaml"))
        except (ValueError, TypeError, PipelineError):
            return False

    def train_prepare(self, stage, job):
        """True when the job's run is already finished; otherwise readies its folder (resume or afresh)"""
        if self.train_finished(job):  # it ended before this stage's record could say so
            return True
        if os.path.isdir(job.out_dir) and os.path.exists(os.path.join(job.out_dir, "metrics.csv")) \
                and not has_checkpoint(job.out_dir):
            dst = move_aside(job.out_dir)
            say("%s: %s holds a run killed before its first checkpoint: moved aside to %s, starting afresh"
                % (stage, rel(job.out_dir), rel(dst)))
        elif has_checkpoint(job.out_dir):
            say("%s: %s: resuming from its checkpoint" % (stage, rel(job.out_dir)))
        return False

    def train_check(self, stage, job, log):
        if not self.train_finished(job):
            if self.c.interrupted:
                raise Interrupted()
            got = eval_of(os.path.join(job.out_dir, "provenance.yaml")).get("samples")
            raise PipelineError(stage, "%s exited 0 at %s of %d samples (stopped by a signal?)"
                                % (job.tool, got, job.steps), command=job.argv, log=log,
                                hint="run the same command again: it resumes from the checkpoint")

    def run_train(self, stage, job, log, tick):
        if self.train_prepare(stage, job):
            return 0
        self.run_cmd(stage, job, log, tick)
        self.train_check(stage, job, log)
        return 0

    def run_trains(self, stage, jobs, log, tick, live, on_done):
        """the trainers of one stage side by side, --jobs at a time, each pinned to its share of the
        CPUs and writing its own log (OUT/<stage>/log.<job>.txt); live maps a running job to its log
        for the progress lines. A failure stops the others with a checkpoint before it is raised."""
        groups = cpu_groups(self.c.args.jobs)
        free = list(range(len(groups)))
        pending = list(jobs)
        running = {}  # job id -> (job, process, its log, group, start time, crashes)

        def stop_all(sig):
            procs = [r[1] for r in running.values()]
            for proc in procs:
                with contextlib.suppress(ProcessLookupError):
                    if proc.poll() is None:
                        proc.send_signal(sig)
            deadline = time.time() + 120
            for proc in procs:
                try:
                    proc.wait(timeout=max(1.0, deadline - time.time()))
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
            self.c.children.clear()

        def start(job, g, crashes=0):
            jlog = self.c.sdir(stage, "log.%s.txt" % job.id)
            with open(log, "a") as lf:
                lf.write("\n# %s: %s on CPU %s, its output in %s\n" % (
                    now_iso(), job.id, ",".join(map(str, groups[g])) if groups[g] else "any", rel(jlog)))
            offset = os.path.getsize(jlog) if os.path.exists(jlog) else 0
            proc = self.spawn(stage, job.argv, jlog, cpus=groups[g])
            self.c.children.add(proc)
            running[job.id] = (job, proc, jlog, g, time.time(), crashes, offset)
            live[job.id] = (jlog, offset)

        try:
            while pending or running:
                while pending and free:
                    job = pending.pop(0)
                    if self.train_prepare(stage, job):
                        on_done(job)
                        continue
                    start(job, free.pop(0))
                if not running:
                    continue
                time.sleep(1.0)
                if self.c.interrupted:
                    raise KeyboardInterrupt
                for jid in list(running):
                    job, proc, jlog, g, t, crashes, offset = running[jid]
                    rc = proc.poll()
                    if rc is None:
                        continue
                    self.c.children.discard(proc)
                    del running[jid]
                    live.pop(jid, None)
                    if rc not in job.ok_rc:
                        why = rebuild_crash(time.time() - t, rc, jlog, offset)
                        if why and crashes < 8:
                            say("%s: %s failed at start (%s); retrying in 15 s (a rebuild in progress?)"
                                % (stage, job.tool, why))
                            time.sleep(15)
                            start(job, g, crashes + 1)
                            continue
                        raise PipelineError(stage, "%s (%s) exited with status %s" % (
                            job.tool, job.id, rc if rc >= 0 else "signal %d" % -rc), command=job.argv, log=jlog,
                            hint=hint_for(job.tool, rc, jlog))
                    self.train_check(stage, job, jlog)
                    free.append(g)
                    on_done(job)
                tick()
        except KeyboardInterrupt:
            self.c.interrupted = True
            say("%s: interrupted; waiting for %d trainer(s) to stop (each writes a checkpoint)" % (stage, len(running)))
            stop_all(signal.SIGINT)
            raise Interrupted()
        except (Interrupted, PipelineError):
            stop_all(signal.SIGINT)  # the others write their checkpoints; nothing is lost
            raise

    def run_launch(self, stage, job, log, tick):
        L = job.launch
        kill_leftovers(L["ros_home"])
        for stale in (L["bag"] + ".active", L["bag"]):
            if os.path.exists(stale):
                dst = move_aside(stale)
                say("%s: %s from an interrupted recording moved aside to %s" % (stage, rel(stale), rel(dst)))
        os.makedirs(L["ros_home"], exist_ok=True)
        port = free_port()
        env = dict(os.environ)
        env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % port, "ROS_IP": "127.0.0.1", "ROS_HOME": L["ros_home"],
                    "ROS_LOG_DIR": os.path.join(L["ros_home"], "log")})
        env.pop("ROS_HOSTNAME", None)
        if not os.path.exists(self.c.ros_setup):
            raise PipelineError(stage, "the ROS workspace setup %s does not exist" % self.c.ros_setup,
                                hint="build first (scripts/build.sh) or pass --ros-setup FILE")
        argv = ["bash", "-c", 'source "$0" >/dev/null && exec roslaunch "$1"', self.c.ros_setup, L["wrapper"]]
        with open(log, "a") as lf:
            offset = lf.tell()
        proc = self.spawn(stage, argv, log, env=env)
        pids_file = os.path.join(L["ros_home"], "pids.txt")
        expected = L["episodes"] * (L["episode_steps"] + 1)
        t0 = time.time()
        last_size, last_growth = -1, time.time()
        closed_since = None
        self.c.current = proc
        try:
            while True:
                try:
                    rc = proc.wait(timeout=1.0)
                except subprocess.TimeoutExpired:
                    rc = None
                if self.c.interrupted:
                    raise KeyboardInterrupt
                text = read_from(log, offset)
                pids = re.findall(r"process\[([^\]]+)\]: started with pid \[(\d+)\]", text)
                if pids:
                    with open(pids_file, "w") as f:
                        f.write("".join("%s %s\n" % (p, n) for n, p in pids))
                # rosbag record -l N closes the bag after N states and N targets, when sim_bridge
                # has stepped its episodes x (steps + 1) control steps and holds still
                closed = os.path.exists(L["bag"]) and not os.path.exists(L["bag"] + ".active")
                if closed and closed_since is None:
                    closed_since = time.time()
                if closed and (re.search(r"\[record_demonstrations-\d+\] process has finished cleanly", text)
                               or time.time() - closed_since > 3):
                    break
                if rc is not None:
                    raise PipelineError(stage, "roslaunch ended (status %s) before the recording closed" % rc,
                                        command=argv, log=log, hint="a required node died: see the log and %s/log"
                                        % rel(L["ros_home"]))
                died = re.search(r"\[([^\]]+)\] process has died", text)
                if died:
                    raise PipelineError(stage, "node %s died during the recording" % died.group(1), command=argv,
                                        log=log, hint="see the node's log under %s/log" % rel(L["ros_home"]))
                active = L["bag"] + ".active"
                size = os.path.getsize(active) if os.path.exists(active) else -1
                if size != last_size:
                    last_size, last_growth = size, time.time()
                elif size >= 0 and time.time() - last_growth > 60:
                    raise PipelineError(stage, "the bag has not grown for 60 s: sim_bridge stopped stepping",
                                        command=argv, log=log, hint="is the policy answering? see the log")
                if time.time() - t0 > L["timeout"]:
                    raise PipelineError(stage, "the recording of %d states did not end within %.0f s"
                                        % (expected, L["timeout"]), command=argv, log=log,
                                        hint="raise the preset's timeout_s, or see the log for a node that hangs")
                if tick:
                    tick()
        except KeyboardInterrupt:
            self.c.interrupted = True
            stop_launch(proc, pids_file)
            raise Interrupted()
        except PipelineError:
            stop_launch(proc, pids_file)
            raise
        finally:
            self.c.current = None
        stop_launch(proc, pids_file)
        say("%s: recorded %s (%d states per topic) in %s; roslaunch stopped"
            % (stage, rel(L["bag"]), expected, fmt_s(time.time() - t0)))
        return 0

    def run_stage(self, stage, pl, key, inputs, binaries, files, index):
        c = self.c
        rec = c.record(stage) or {}
        state, note = state_of(c, stage, pl)
        if state == "done" and not c.args.force:
            say("%d/%d %s: done, skipped (%s)" % (index + 1, len(STAGES), stage, note))
            return "skipped"
        if state != "partial" and os.path.exists(c.sdir(stage)):
            dst = move_aside(c.sdir(stage))
            say("%s: %s; the previous run moved aside to %s" % (stage, "--force" if state == "done" else note,
                                                                 rel(dst)))
            rec = {}
        resuming = state == "partial"
        os.makedirs(c.sdir(stage), exist_ok=True)
        for path, text in pl.files.items():
            atomic_write(path, text)
        log = c.sdir(stage, "log.txt")
        jobs_done = list(rec.get("jobs_done") or []) if resuming else []
        wall_before = float(rec.get("wall_seconds") or 0.0) if resuming else 0.0
        t_stage = time.time()
        record = {"stage": stage, "status": "running", "key": key, "preset": c.p["preset"],
                  "started": rec.get("started", now_iso()) if resuming else now_iso(),
                  "inputs": {k: {"path": rel(pl.inputs[k]), "sha256": v} for k, v in inputs.items()},
                  "config": pl.config,
                  "binaries": {os.path.basename(b): dict({"path": rel(b if os.path.isabs(b) else c.tool(b))},
                                                         **c.bin_info[os.path.basename(b)]) for b in pl.binaries},
                  "files": files, "commands": pl.commands(), "outputs": {k: rel(v) for k, v in pl.outputs.items()},
                  "samples_total": pl.samples_total, "jobs_done": jobs_done, "wall_seconds": wall_before}
        if resuming and rec.get("exit_status"):
            record["exit_status"] = dict(rec["exit_status"])  # eval_imitation's 2s of an earlier sitting
        write_record(c, stage, record)
        est = estimate(c, stage, pl)
        rest = remaining_estimate(c, index + 1)
        say("%d/%d %s: %s (%d job%s%s) log %s; ETA %s%s"
            % (index + 1, len(STAGES), stage, "resuming" if resuming else "running", len(pl.jobs),
               "" if len(pl.jobs) == 1 else "s", ", %d done" % len(jobs_done) if jobs_done else "", rel(log),
               ("~" + fmt_s(est)) if est else "unknown", ", pipeline ~%s more" % fmt_s(est + rest) if est and rest
               is not None else ""))
        every = c.args.progress_every
        state_box = {"last": time.time(), "first": None}
        done_samples = sum(j.steps for j in pl.jobs if j.id in jobs_done)

        live = {}  # the running trainers: job id -> (log, offset of this sitting's output)

        def finish(job):
            nonlocal done_samples
            if job.kind == "train":
                done_samples += job.steps
            jobs_done.append(job.id)
            record["jobs_done"] = jobs_done
            record["wall_seconds"] = round(wall_before + time.time() - t_stage, 3)
            write_record(c, stage, record)

        def tick(job, what=None):
            now = time.time()
            total_done, measurable = None, True
            if job.kind == "train":
                progs = [progress_of(lg, off) for lg, off in live.values()]
                total_done = done_samples + sum(p[0] for p in progs if p)
                # a trainer without its first progress line yet (a resumed one then jumps to its
                # checkpoint's count) gives no rate; nor does the tick a trainer starts or ends on
                measurable = all(progs)
            elif job.progress_glob:
                total_done = sum((progress_of(p) or (0, 0))[0] for p in glob.glob(job.progress_glob))
            who = (tuple(sorted(live)), len(jobs_done))
            if not measurable or state_box.get("who") != who:
                state_box["first"], state_box["who"] = None, who
            if total_done is not None and measurable:
                if state_box["first"] is None or total_done < state_box["first"][1]:
                    state_box["first"] = (now, total_done)
                t1, s1 = state_box["first"]
                if now - t1 > 5 and total_done > s1:
                    c.rates[pl.rate_kind] = (total_done - s1) / (now - t1)
            if now - state_box["last"] < every:
                return
            state_box["last"] = now
            elapsed = wall_before + now - t_stage
            line = "%s: %s, elapsed %s" % (stage, what or job.id, fmt_s(elapsed))
            if total_done is not None and pl.samples_total:
                rate = c.rates.get(pl.rate_kind)
                eta = (pl.samples_total - total_done) / rate + 10 * (len(pl.jobs) - len(jobs_done)) if rate \
                    else est and max(0.0, est - elapsed)
                line += ", %d/%d samples at %s samples/s, ETA %s" % (
                    total_done, pl.samples_total, "%.0f" % rate if rate else "?", fmt_s(eta))
            elif est:
                line += ", ETA ~%s" % fmt_s(max(0.0, est - elapsed))
            say(line)

        parallel = [j for j in pl.jobs if j.kind == "train" and j.id not in jobs_done] if c.args.jobs > 1 else []
        if len(parallel) > 1:
            record["parallel_jobs"] = c.args.jobs
            say("%s: %d trainers, %d at a time, each on its own CPU share" % (stage, len(parallel), c.args.jobs))
        else:
            parallel = []
        try:
            for job in pl.jobs:
                if job.id in jobs_done:
                    continue
                if job in parallel:
                    self.run_trains(stage, parallel, log, lambda: tick(parallel[0], "%d trainer(s) running" % len(live)),
                                    live, finish)
                    continue
                live.clear()
                live[job.id] = (log, os.path.getsize(log) if os.path.exists(log) else 0)
                step = lambda job=job: tick(job)  # noqa: E731
                if job.kind == "train":
                    self.run_train(stage, job, log, step)
                elif job.kind == "cmd":
                    rc = self.run_cmd(stage, job, log, step)
                    if rc != 0:
                        record.setdefault("exit_status", {})[job.id] = rc
                        say("%s: %s exited with status %d (recorded: %s)" % (stage, job.id, rc, hint_for(job.tool, rc, log)))
                elif job.kind == "launch":
                    self.run_launch(stage, job, log, step)
                elif job.kind == "py":
                    try:
                        job.func()
                    except (KeyError, ValueError, OSError, ZeroDivisionError, TypeError) as e:
                        raise PipelineError(stage, "computing %s failed: %s: %s" % (job.id, type(e).__name__, e), log=log,
                                            hint="check the evaluation files this stage reads")
                finish(job)
        except (Interrupted, PipelineError, KeyboardInterrupt):
            # the time of this sitting counts: a resumed stage's wall time is the sum of its sittings
            record["wall_seconds"] = round(wall_before + time.time() - t_stage, 3)
            write_record(c, stage, record)
            raise
        missing = [p for p in pl.outputs.values() if not os.path.exists(p)]
        if missing:
            raise PipelineError(stage, "the stage finished without writing %s" % rel(missing[0]), log=log,
                                hint="see the log: the tool may have written elsewhere")
        record["status"] = "done"
        record["finished"] = now_iso()
        record["wall_seconds"] = round(wall_before + time.time() - t_stage, 3)
        record["output_sha256"] = {k: sha256_file(v) for k, v in pl.outputs.items() if os.path.isfile(v)}
        record["manifest"] = pl.summary() if pl.summary else {}
        write_record(c, stage, record)
        if pl.samples_total and record["wall_seconds"] > 0 and not resuming:
            c.rates.setdefault(pl.rate_kind, pl.samples_total / record["wall_seconds"])
        say("%d/%d %s: done in %s (pipeline elapsed %s)" % (index + 1, len(STAGES), stage,
                                                            fmt_s(record["wall_seconds"]), fmt_s(time.time() - c.t0)))
        return "ran"


def remaining_estimate(c, start):
    total = 0.0
    for st in STAGES[start:]:
        if st not in c.selected:
            continue
        try:
            pl = PLANNERS[st](c)
        except (NotReady, PipelineError):
            pl = None
        if pl is not None and getattr(pl, "missing_tool", None):
            continue
        try:
            if pl is not None and state_of(c, st, pl)[0] == "done":
                continue
        except PipelineError:
            pass
        e = estimate(c, st, pl) if pl is not None else None
        total += e if e is not None else estimate_unplanned(c, st)
    return total


def estimate_unplanned(c, st):
    """an ETA for a stage whose inputs do not exist yet: its samples at the preset's rate, or its last run"""
    s = c.p.get(st) or {}
    prev = previous_wall(c, st)
    if st in ("expert", "ipmd"):
        kind = "train_sac" if st == "expert" else "train_ipmd"
        rate = c.rates.get(kind) or float(c.p["rates"].get(kind, 100))
        return float(s.get("samples", 0)) * len(c.seeds) / rate + 10 * len(c.seeds)
    if st == "adaptation":
        runs = sum(len(r.get("seeds") or []) for r in (s.get("runs") or []))
        rate = c.rates.get("adaptation") or float(c.p["rates"].get("adaptation", 100))
        return float(s.get("samples", 0)) * runs / rate + 10 * runs
    if prev:
        return prev[0]
    return 30.0 if st != "report" else 10.0


def rebuild_crash(ran_s, rc, log, offset):
    """why a child that failed within 5 s looks like a binary replaced under it by a rebuild (the
    loader cannot resolve it, or it crashed on a half-written file), else None"""
    if ran_s >= 5:
        return None
    loader = rc == 127 and re.search(r"undefined symbol|error while loading shared libraries|not found",
                                     read_from(log, offset))
    if loader:
        return "the loader: %s" % loader.group(0)
    if rc < 0 and -rc in (signal.SIGBUS, signal.SIGSEGV, signal.SIGILL):
        return "signal %d" % -rc
    return None


def read_from(path, offset):
    try:
        with open(path, "rb") as f:
            f.seek(offset)
            return f.read().decode(errors="replace")
    except OSError:
        return ""


def has_checkpoint(run):
    gens = os.path.join(run, "checkpoints")
    if os.path.isdir(gens) and any(os.path.exists(os.path.join(gens, g, "MANIFEST.yaml")) for g in os.listdir(gens)):
        return True
    return os.path.exists(os.path.join(run, "checkpoint.pt"))


def ours(pid, ros_home):
    """the process is one this pipeline's roslaunch started (its environment names our ROS_HOME)"""
    try:
        with open("/proc/%d/environ" % pid, "rb") as f:
            return ("ROS_HOME=%s" % ros_home).encode() in f.read().split(b"\0")
    except OSError:
        return False


def kill_leftovers(ros_home):
    """nodes of a roslaunch killed with the pipeline (SIGKILL leaves roslaunch's nodes running)"""
    pids_file = os.path.join(ros_home, "pids.txt")
    if not os.path.exists(pids_file):
        return
    with open(pids_file) as f:
        pids = [int(line.split()[0]) for line in f if line.strip()]
    live = [p for p in pids if ours(p, ros_home)]
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        live = [p for p in live if ours(p, ros_home)]
        if not live:
            break
        say("stopping %d leftover node(s) of an interrupted recording: %s" % (len(live), live))
        for p in live:
            with contextlib.suppress(ProcessLookupError):
                os.kill(p, sig)
        time.sleep(3)
    os.remove(pids_file)


def stop_launch(proc, pids_file):
    """SIGINT to roslaunch (it stops its nodes and the master), then harder; then any node left"""
    for sig, wait in ((signal.SIGINT, 20), (signal.SIGTERM, 10), (signal.SIGKILL, 5)):
        if proc.poll() is not None:
            break
        with contextlib.suppress(ProcessLookupError):
            proc.send_signal(sig)
        try:
            proc.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            pass
    ros_home = os.path.dirname(pids_file)
    kill_leftovers(ros_home)


def hint_for(tool, rc, log):
    text = "\n".join(tail(log, 40))
    if rc == 127 and re.search(r"undefined symbol|error while loading shared libraries", text):
        return "the binary does not match its libraries (a stale build or one in progress): scripts/build.sh"
    if rc is not None and rc < 0:
        return "killed by signal %d: out of memory (see dmesg) or a binary rebuilt under it; run again" % -rc
    if tool == "eval_imitation" and rc == 2:
        return "the policy missed the expert bar (more samples: a larger preset)"
    if tool == "make_gait" and rc == 2:
        return "the IK did not converge everywhere or left the joint limits: check the gait parameters"
    if "nothing to resume from" in text:
        return "a run folder without a checkpoint: move it aside and run again"
    if "ConfigError" in text or "error:" in text:
        return "a usage or configuration error: the tool's message in the log names the file, the key and the fix"
    if tool in ("run_study.py",):
        return "see the run's log under OUT/adaptation/work/<run>/run.log"
    return "see the log; fix the cause and run the same command again (finished stages are skipped)"


# ----------------------------------------------------------------------------------------------

def list_states(c, selected):
    print("%-12s %-8s %s" % ("stage", "state", "note"))
    for st in STAGES:
        try:
            pl = PLANNERS[st](c)
            if st == "report" and getattr(pl, "missing_tool", None):
                print("%-12s %-8s %s" % (st, "skipped", "make_report.py not found"))
                continue
            state, note = state_of(c, st, pl)
        except NotReady as e:
            state, note = ("missing", "waits for: %s" % e) if c.record(st) is None else ("stale", "its inputs: %s" % e)
        except PipelineError as e:
            state, note = "missing", e.what
        print("%-12s %-8s %s%s" % (st, state, note, "" if st in selected else "  (not selected)"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="smoke", help="smoke | small | paper, or a preset YAML (default: smoke)")
    ap.add_argument("--out", help="output folder (default: results/pipeline/<preset>)")
    ap.add_argument("--seeds", help="comma-separated seeds, replacing the preset's (e.g. 0,1,2)")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one preset value, e.g. --set analysis.epochs=50 --set expert.samples=1e5")
    ap.add_argument("--jobs", type=int, default=1, metavar="N",
                    help="run N trainers of a stage side by side (the seeds of expert and ipmd), each pinned to "
                         "its share of the CPUs; on a 2-core machine --jobs 2 trains faster in all (README)")
    ap.add_argument("--list", action="store_true", help="print each stage's state (done/partial/stale/missing), run nothing")
    ap.add_argument("--only", choices=STAGES, help="run only this stage (the earlier ones must be done)")
    ap.add_argument("--from", dest="from_", choices=STAGES, help="run from this stage on (the earlier ones must be done)")
    ap.add_argument("--to", choices=STAGES, help="stop after this stage")
    ap.add_argument("--force", action="store_true", help="run the selected stages even when done (the old run is moved aside)")
    ap.add_argument("--bin", default=os.environ.get("CASSIE_IRL_BIN", os.path.join(ROOT, "catkin_ws/devel/lib/cassie_irl")),
                    help="folder of the tools (default: $CASSIE_IRL_BIN, else catkin_ws/devel/lib/cassie_irl)")
    ap.add_argument("--ros-setup", default=os.path.join(ROOT, "catkin_ws/devel/setup.bash"),
                    help="the workspace setup sourced for roslaunch")
    ap.add_argument("--progress-every", type=float, default=30.0, help="seconds between progress lines (default 30)")
    a = ap.parse_args()

    if a.jobs < 1:
        sys.stderr.write("%s error: --jobs %d: give 1 or more trainers at a time (2 on a 2-core machine)\n"
                         % (TAG, a.jobs))
        return 1
    try:
        seeds = [int(s) for s in a.seeds.split(",")] if a.seeds else None
    except ValueError:
        sys.stderr.write("%s error: --seeds '%s': write comma-separated integers, e.g. 0,1,2\n" % (TAG, a.seeds))
        return 1
    try:
        preset, ppath = load_preset(a.preset, seeds, a.set)
    except PipelineError as e:
        sys.stderr.write("%s error: %s\n" % (TAG, e.what))
        return 1
    c = Ctx(a, preset, ppath)
    if a.only:
        selected = [a.only]
    else:
        i0 = STAGES.index(a.from_) if a.from_ else 0
        i1 = STAGES.index(a.to) if a.to else len(STAGES) - 1
        selected = STAGES[i0:i1 + 1]
    c.selected = selected
    if len(c.seeds) < 3:
        say("warning: %d seed(s); the paper's comparisons need >= 3 (the intervals need >= 2)" % len(c.seeds))
    if a.list:
        list_states(c, selected)
        return 0

    os.makedirs(c.out, exist_ok=True)
    lock = open(os.path.join(c.out, ".lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        sys.stderr.write("%s error: another reproduce.py is running on %s (it holds %s/.lock)\n"
                         % (TAG, rel(c.out), rel(c.out)))
        return 1

    def on_term(signum, frame):
        c.interrupted = True
        for proc in [c.current] + list(c.children):
            if proc is not None and proc.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    proc.send_signal(signal.SIGTERM)

    signal.signal(signal.SIGTERM, on_term)
    signal.signal(signal.SIGHUP, on_term)
    # Ctrl-C: KeyboardInterrupt, also when started with SIGINT ignored (a background job of a script)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    say("preset %s (%s), seeds %s, out %s; %s; commit %s" % (preset["preset"], rel(ppath), c.seeds, rel(c.out),
                                                            machine(), git_commit()[0]))
    runner = Runner(c)
    ran = []
    for i, st in enumerate(STAGES):
        if st not in selected:
            continue
        try:
            try:
                pl = PLANNERS[st](c)
            except NotReady as e:
                raise PipelineError(st, "its inputs are not there: %s" % e,
                                    hint="run the earlier stages first (without --only/--from)")
            if st == "report" and getattr(pl, "missing_tool", None):
                say("%d/%d report: make_report.py not found (%s); the report stage is skipped"
                    % (i + 1, len(STAGES), rel(pl.missing_tool)))
                os.makedirs(c.sdir("report"), exist_ok=True)
                if (c.record("report") or {}).get("status") == "done":
                    move_aside(c.sdir("report"))
                    os.makedirs(c.sdir("report"), exist_ok=True)
                write_record(c, "report", {"stage": "report", "status": "skipped",
                                           "reason": "make_report.py not found", "checked": now_iso()})
                write_manifest(c)
                ran.append((st, "not run (make_report.py not found)"))
                continue
            for prior in STAGES[:i]:
                if prior in selected:
                    continue
                ppl = PLANNERS[prior](c)
                if prior == "report":
                    continue
                state = state_of(c, prior, ppl)[0]
                if state != "done":
                    raise PipelineError(st, "the earlier stage %s is %s" % (prior, state),
                                        hint="run it first: drop --only/--from, or use --from %s" % prior)
            key, inputs, binaries, files = stage_key(c, pl)
            r = runner.run_stage(st, pl, key, inputs, binaries, files, i)
            ran.append((st, r))
            write_manifest(c)
        except NotReady as e:
            err = PipelineError(st, "its inputs are not there: %s" % e, hint="run the earlier stages first")
            return fail(c, err)
        except PipelineError as e:
            if e.stage is None:
                e.stage = st
            return fail(c, e)
        except Interrupted:
            write_manifest(c)
            say("interrupted in stage %s after %s; run the same command again to resume (finished jobs are kept, "
                "the trainers resume from their checkpoints)" % (st, fmt_s(time.time() - c.t0)))
            return 130
    write_manifest(c)
    say("pipeline done in %s: %s; manifest %s" % (fmt_s(time.time() - c.t0),
                                                  ", ".join("%s %s" % (s, r) for s, r in ran) or "nothing selected",
                                                  rel(os.path.join(c.out, "manifest.yaml"))))
    return 0


def fail(c, e):
    with contextlib.suppress(Exception):
        write_manifest(c)
    lines = ["%s FAILED in stage '%s': %s" % (TAG, e.stage, e.what)]
    if e.command:
        lines.append("  command: %s" % " ".join(shlex.quote(str(x)) for x in e.command))
    if e.log:
        lines.append("  log: %s; its last lines:" % rel(e.log))
        lines += ["    | " + (l if len(l) <= 600 else l[:600] + " ...") for l in tail(e.log, 15)]
    if e.hint:
        lines.append("  hint: %s" % e.hint)
    lines.append("  the earlier stages' outputs are intact; after the fix, run the same command again: finished "
                 "stages are skipped and this one resumes")
    sys.stderr.write("\n".join(lines) + "\n")
    sys.stderr.flush()
    return 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # --list | head
        sys.exit(0)
