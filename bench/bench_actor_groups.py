#!/usr/bin/python3
"""Samples/s into the learner against the number of actor groups (issue 18), and the same
learner in process with as many environments, measured one after the other in one run:

  bench/bench_actor_groups.py [--groups 1,2,4] [--seconds 60] [--warmup 40] [--config FILE]
                              [--bin DIR] [--no-inprocess] [--acting central,local]
                              [--local-rate HZ]

graph  N: roslaunch cassie_irl actor_groups.launch groups:=N (N lockstep sim_bridges, the
          sac_trainer acting for all in one batch; launch/actor_groups.launch)
local  N: the same with acting:=local (each group's own policy node acts with the published actor,
          refreshed every 1000 samples; --acting central,local measures both); --local-rate HZ
          paces the groups to HZ steps/s in all (each group's policy node max_rate HZ / N)
inproc N: train_sac on the same training file with num_envs N (the fast path)

Both on the config's SAC and learner settings (default config/sac_imitation.yaml: batch 256,
one update per 4 transitions, concurrent updates), with updates from 1000 samples on and no
evaluations or checkpoints in the window. The rate is the learner's logged step count over the
measured window, after a warm-up (wall clock). Prints a Markdown table: samples/s, updates/s,
graph / in-process, and the graph's cost per transition (1/graph - 1/inproc, in microseconds of
the whole machine). Needs the workspace built and sourced (catkin_ws/devel/setup.bash).
"""
import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def last_row(run):
    path = os.path.join(run, "metrics.csv")
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError:
        return None
    if len(lines) < 2:
        return None
    head = lines[0].split(",")
    try:
        return dict(zip(head, (float(x) for x in lines[-1].split(","))))
    except ValueError:
        return None


def measure(argv, run, env, warmup, seconds, log_path):
    """starts argv, waits warmup s after the first logged row, then samples the logged steps for seconds"""
    log = open(log_path, "w")
    p = subprocess.Popen(argv, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True, cwd=ROOT)
    points, ups = [], []
    try:
        t_end = time.time() + 300
        while time.time() < t_end and last_row(run) is None and p.poll() is None:
            time.sleep(0.5)
        if last_row(run) is None:
            raise RuntimeError("%s logged nothing (see %s)" % (argv[0], log_path))
        time.sleep(warmup)
        t0 = time.time()
        prev = None
        while time.time() - t0 < seconds and p.poll() is None:
            r = last_row(run)
            if r and (prev is None or r["step"] != prev):
                points.append((time.time(), r["step"]))
                ups.append(r["updates_per_s"])
                prev = r["step"]
            time.sleep(0.2)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
            try:
                p.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        log.close()
    if len(points) < 2:
        raise RuntimeError("too few logged rows in the window (see %s)" % log_path)
    (ta, sa), (tb, sb) = points[0], points[-1]
    return (sb - sa) / (tb - ta), sum(ups) / len(ups)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--groups", default="1,2,4")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--warmup", type=float, default=40.0)
    ap.add_argument("--config", default=os.path.join(ROOT, "config/sac_imitation.yaml"))
    ap.add_argument("--bin", default=os.path.join(ROOT, "catkin_ws/devel/lib/cassie_irl"))
    ap.add_argument("--no-inprocess", action="store_true")
    ap.add_argument("--acting", default="central", help="central, local, or both (central,local)")
    ap.add_argument("--local-rate", type=float, default=0.0,
                    help="local acting: the groups' steps/s in all (0: free-running)")
    a = ap.parse_args()
    actings = [x for x in a.acting.split(",") if x]
    if not actings or any(x not in ("central", "local") for x in actings):
        sys.exit("bench_actor_groups: --acting takes central, local or central,local")
    kinds = [("graph" if x == "central" else "local") for x in actings]
    groups = [int(g) for g in a.groups.split(",")]
    if any(g < 1 or g > 4 for g in groups):
        sys.exit("bench_actor_groups: --groups takes 1 to 4 (actor_groups.launch starts at most 4 on one host)")
    work = tempfile.mkdtemp(prefix="bench_actor_groups_")
    with open(a.config) as f:
        base = yaml.safe_load(f)
    results = []
    try:
        for n in groups:
            row = {"groups": n}
            for kind in kinds + ([] if a.no_inprocess else ["inproc"]):
                c = yaml.safe_load(yaml.safe_dump(base))
                c["learner"].update({"total_steps": 100000000, "start_steps": 1000, "update_after": 1000,
                                     "eval_every": 0, "checkpoint_every": 0, "log_every": 200})
                c["num_envs"] = n
                cfg = os.path.join(work, "%s_%d.yaml" % (kind, n))
                with open(cfg, "w") as f:
                    yaml.safe_dump(c, f)
                run = os.path.join(work, "%s_%d_run" % (kind, n))
                env = dict(os.environ)
                if kind in ("graph", "local"):
                    port = free_port()
                    env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % port, "ROS_IP": "127.0.0.1",
                                "ROS_HOME": os.path.join(work, "ros_home")})
                    argv = ["roslaunch", "-p", str(port), "cassie_irl", "actor_groups.launch", "groups:=%d" % n,
                            "config:=" + cfg, "out_dir:=" + run] + (["acting:=local", "max_rate:=%g" % (a.local_rate / n)] if kind == "local" else [])
                else:
                    argv = [os.path.join(a.bin, "train_sac"), cfg, "--out", run]
                rate, ups = measure(argv, run, env, a.warmup, a.seconds, os.path.join(work, "%s_%d.log" % (kind, n)))
                row[kind] = (rate, ups)
                print("bench_actor_groups: %s, %d group(s)/env(s): %.0f samples/s, %.0f updates/s"
                      % (kind, n, rate, ups), flush=True)
            results.append(row)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("\n| groups | acting | graph samples/s | graph updates/s | in-process samples/s (num_envs = groups) | "
          "graph / in-process | graph cost per transition |")
    print("|---|---|---|---|---|---|---|")
    for r in results:
        for kind in kinds:
            g = r[kind]
            acting = "central" if kind == "graph" else "local"
            if "inproc" in r:
                i = r["inproc"]
                print("| %d | %s | %.0f | %.0f | %.0f | %.2f | %.0f us |" % (
                    r["groups"], acting, g[0], g[1], i[0], g[0] / i[0], 1e6 * (1.0 / g[0] - 1.0 / i[0])))
            else:
                print("| %d | %s | %.0f | %.0f | - | - | - |" % (r["groups"], acting, g[0], g[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
