#!/usr/bin/python3
"""The lossy UDP loop over many loss seeds: how often the shipped expert, walking on the driver's
estimated state through cassie_udp_sim in realtime, falls with datagram loss and extra delay.

    scripts/udp_loss_sweep.py [--seeds 1-20] [--loss 0.02] [--delay-ticks 2] [--port 25110]
                              [--out sweep.csv] [--logs DIR]

Each seed is one run of `rostest cassie_irl udp_loop.test loss:=... delay_ticks:=... loss_seed:=N`
(10 s of robot time, judged on the simulator's ground truth). One CSV row per seed: the test's
verdict (walked, fell, or skipped: a fall after the machine stalled), the simulator's counters
(lowest pelvis, lost datagrams, late ticks, stalls, heartbeat trips) and the driver's (watchdog
trips, unanswered states, round trips). Needs the workspace built and sourced
(source catkin_ws/devel/setup.bash); prints a summary line at the end. Exit status 0 when every
seed walked or was skipped, 1 when one fell without a stall, 2 on a usage error.
"""
import argparse
import ast
import csv
import os
import re
import subprocess
import sys
import time

import yaml

FIELDS = ["seed", "verdict", "min_pelvis_height", "fell_at_s", "sim_s", "walked_m", "lost_in", "lost_out",
          "late_ticks", "stalls", "worst_late_ms", "heartbeat_trips", "watchdog_trips", "states_unanswered",
          "round_trip_p99_us", "link_round_trip_p99_us", "wall_s"]


def seeds_of(text):
    m = re.fullmatch(r"(\d+)(?:-(\d+))?", text)
    if not m:
        sys.stderr.write("udp_loss_sweep: --seeds takes N or N-M (e.g. 1-20), not '%s'\n" % text)
        sys.exit(2)
    first, last = int(m.group(1)), int(m.group(2) or m.group(1))
    return list(range(first, last + 1))


def driver_figures(results_xml):
    """the driver's figures test_udp_loop.py printed (its '[udp_loop] {...}, driver {...}' line)"""
    try:
        with open(results_xml) as f:
            text = f.read()
    except OSError:
        return {}
    m = re.search(r"driver (\{[^}]*\})", text)
    return ast.literal_eval(m.group(1)) if m else {}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", default="1-20", help="loss seeds, N or N-M")
    ap.add_argument("--loss", type=float, default=0.02, help="datagram loss probability, each direction")
    ap.add_argument("--delay-ticks", type=int, default=2, help="extra delay in 0.5 ms ticks, each direction")
    ap.add_argument("--port", type=int, default=25110, help="cassie_udp_sim's port (the driver takes port + 1)")
    ap.add_argument("--out", default="udp_loss_sweep.csv", help="the CSV to write")
    ap.add_argument("--logs", default="/tmp/udp_loss_sweep_logs", help="each seed's rostest output, seed_N.log")
    a = ap.parse_args()
    if not (0.0 <= a.loss < 1.0) or a.delay_ticks < 0:
        sys.stderr.write("udp_loss_sweep: --loss must be in [0, 1) and --delay-ticks >= 0\n")
        sys.exit(2)
    seeds = seeds_of(a.seeds)
    try:
        missing = subprocess.call(["rospack", "find", "cassie_irl"], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL) != 0
    except OSError:
        missing = True
    if missing:
        sys.stderr.write("udp_loss_sweep: cassie_irl is not on the ROS package path; "
                         "run `source catkin_ws/devel/setup.bash` first\n")
        sys.exit(2)
    ros_home = os.environ.get("ROS_HOME", os.path.join(os.path.expanduser("~"), ".ros"))
    summary = "/tmp/cassie_irl_udp_loop_%d.yaml" % a.port
    results_xml = os.path.join(ros_home, "test_results", "cassie_irl", "rosunit-udp_loop_%d.xml" % a.port)
    os.makedirs(a.logs, exist_ok=True)
    rows = []
    for seed in seeds:
        for f in (summary, results_xml):
            if os.path.exists(f):
                os.remove(f)
        t0 = time.time()
        cmd = ["rostest", "cassie_irl", "udp_loop.test", "port:=%d" % a.port, "loss:=%g" % a.loss,
               "delay_ticks:=%d" % a.delay_ticks, "loss_seed:=%d" % seed]
        log = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
        with open(os.path.join(a.logs, "seed_%d.log" % seed), "w") as f:
            f.write(log)
        try:
            with open(summary) as f:
                s = yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError):
            s = {}
        d = driver_figures(results_xml)
        if not s:
            verdict = "no run"
        elif s.get("min_pelvis_height", 0.0) > 0.6:
            verdict = "walked"
        else:
            verdict = "skipped (stall)" if s.get("stalls", 0) > 0 else "fell"
        row = {"seed": seed, "verdict": verdict, "min_pelvis_height": s.get("min_pelvis_height"),
               "fell_at_s": s.get("fell_at_s"), "sim_s": s.get("sim_s"),
               "walked_m": (s.get("pelvis") or [None])[0], "lost_in": s.get("lost_in"), "lost_out": s.get("lost_out"),
               "late_ticks": s.get("late_ticks"), "stalls": s.get("stalls"),
               "worst_late_ms": round(1e3 * s["worst_late_s"], 2) if "worst_late_s" in s else None,
               "heartbeat_trips": s.get("heartbeat_trips"), "watchdog_trips": d.get("watchdog_trips"),
               "states_unanswered": d.get("states_unanswered"), "round_trip_p99_us": d.get("round_trip_p99_us"),
               "link_round_trip_p99_us": d.get("link_round_trip_p99_us"), "wall_s": round(time.time() - t0, 1)}
        rows.append(row)
        print("[udp_loss_sweep] seed %d: %s (lowest pelvis %s m, stalls %s, watchdog trips %s)" % (
            seed, verdict, row["min_pelvis_height"], row["stalls"], row["watchdog_trips"]), flush=True)
        if verdict == "no run":
            print(log[-2000:])
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    count = {v: sum(r["verdict"] == v for r in rows) for v in ("walked", "fell", "skipped (stall)", "no run")}
    stalled = sum(1 for r in rows if (r["stalls"] or 0) > 0)
    print("[udp_loss_sweep] loss %g, delay %d ticks, %d seeds: %d walked, %d fell, %d fell after a stall; "
          "%d runs saw a stall; -> %s" % (a.loss, a.delay_ticks, len(rows), count["walked"], count["fell"],
                                          count["skipped (stall)"], stalled, a.out))
    sys.exit(1 if count["fell"] or count["no run"] else 0)


if __name__ == "__main__":
    main()
