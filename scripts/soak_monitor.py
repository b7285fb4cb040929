#!/usr/bin/python3
"""Samples a running soak graph (launch/soak.launch) for --seconds: each node's resident memory and
CPU from /proc, the rates of its streams, and sim_bridge's figures (BridgeStats); writes
soak.csv (one row per sample), summary.yaml and soak.png into --out. Used by scripts/soak.sh."""
import argparse
import math
import os
import sys
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
import yaml
from cassie_irl.msg import BridgeStats, CassieState, FeatureAttribution, PDTarget, RewardTerms

NODES = ["/cassie/sim_bridge", "/cassie/policy", "/cassie/reward_net", "/cassie/feature_attribution",
         "/record_walk", "/rosout"]
TOPICS = {"state": ("/cassie/state", CassieState), "pd_target": ("/cassie/pd_target", PDTarget),
          "reward": ("/cassie/reward_net/reward", RewardTerms),
          "attribution": ("/cassie/feature_attribution/attribution", FeatureAttribution)}
NOMINAL_HZ = 2000.0 / 60.0
CLK = os.sysconf("SC_CLK_TCK")


def node_pid(master, name):
    try:
        uri = master.lookupNode(name)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/soak_monitor")
        return pid if code == 1 else None
    except Exception:  # a node between respawns
        return None


def proc_sample(pid):
    """(rss MB, cpu seconds) of a process, or None when it is gone"""
    try:
        with open("/proc/%d/status" % pid) as f:
            rss = next(int(l.split()[1]) for l in f if l.startswith("VmRSS:")) / 1024.0
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        cpu = (int(fields[11]) + int(fields[12])) / CLK
        return rss, cpu
    except (OSError, StopIteration, ValueError, IndexError):
        return None


def pct(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    return v[min(len(v) - 1, int(p * (len(v) - 1) + 0.5))]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seconds", type=float, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--period", type=float, default=5.0, help="s between samples")
    ap.add_argument("--warmup", type=float, default=0.2, help="share of the run before memory counts as warm")
    ap.add_argument("--bag", default="", help="the recording, whose size is reported")
    ap.add_argument("--fifo", action="store_true", help="recorded in the summary: the policy node and sim_bridge's "
                    "intake ran under SCHED_FIFO (soak.sh --fifo)")
    a = ap.parse_args(rospy.myargv()[1:])
    os.makedirs(a.out, exist_ok=True)
    rospy.init_node("soak_monitor", disable_signals=True)
    master = rosgraph.Master("/soak_monitor")

    lock = threading.Lock()
    counts = {k: 0 for k in TOPICS}
    stats = []

    def counter(key):
        def cb(_):
            with lock:
                counts[key] += 1
        return cb

    subs = [rospy.Subscriber(t, cls, counter(k), queue_size=200, tcp_nodelay=True) for k, (t, cls) in TOPICS.items()]
    subs.append(rospy.Subscriber("/cassie/sim_bridge/stats", BridgeStats, lambda m: stats.append((time.time(), m))))

    rows, t0 = [], time.time()
    last_counts, last_cpu, last_t = dict(counts), {}, t0
    while time.time() - t0 < a.seconds and not rospy.is_shutdown():
        time.sleep(max(0.0, a.period - (time.time() - last_t)))
        now = time.time()
        with lock:
            c = dict(counts)
        row = {"t": round(now - t0, 2)}
        for k in TOPICS:
            row[k + "_hz"] = (c[k] - last_counts[k]) / (now - last_t)
        for n in NODES:
            pid = node_pid(master, n)
            s = proc_sample(pid) if pid else None
            key = n.strip("/").replace("/", "_")
            if s is None:
                row[key + "_rss_mb"], row[key + "_cpu_pct"] = float("nan"), float("nan")
                continue
            rss, cpu = s
            prev = last_cpu.get(n)
            row[key + "_rss_mb"] = rss
            row[key + "_cpu_pct"] = 100.0 * (cpu - prev[1]) / (now - last_t) if prev and prev[0] == pid else float("nan")
            last_cpu[n] = (pid, cpu)
        rows.append(row)
        last_counts, last_t = c, now
        print("[soak] t %6.0f s  state %.2f Hz  reward %.2f Hz  attribution %.2f Hz  sim_bridge %.1f MB" % (
            row["t"], row["state_hz"], row["reward_hz"], row["attribution_hz"],
            row.get("cassie_sim_bridge_rss_mb", float("nan"))), flush=True)

    if not rows:
        print("[soak] error: no sample was taken", file=sys.stderr)
        return 1
    keys = list(rows[0].keys())
    with open(os.path.join(a.out, "soak.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join("%.4g" % r.get(k, float("nan")) for k in keys) + "\n")

    duration = rows[-1]["t"]
    warm = [r for r in rows if r["t"] >= a.warmup * duration] or rows
    summary = {"seconds": duration, "period_s": a.period, "samples": len(rows), "warmup_share": a.warmup,
               "nominal_state_hz": NOMINAL_HZ, "fifo": a.fifo, "nodes": {}, "streams": {}}
    for n in NODES:
        key = n.strip("/").replace("/", "_")
        rss = [r[key + "_rss_mb"] for r in warm if not math.isnan(r[key + "_rss_mb"])]
        cpu = [r[key + "_cpu_pct"] for r in rows if not math.isnan(r[key + "_cpu_pct"])]
        if not rss:
            summary["nodes"][n] = {"seen": False}
            continue
        hours = max(1e-9, (warm[-1]["t"] - warm[0]["t"]) / 3600.0)
        summary["nodes"][n] = {"seen": True, "rss_warm_mb": round(rss[0], 2), "rss_end_mb": round(rss[-1], 2),
                               "rss_peak_mb": round(max(rss), 2), "growth_mb": round(rss[-1] - rss[0], 2),
                               "growth_mb_per_h": round((rss[-1] - rss[0]) / hours, 2),
                               "cpu_mean_pct": round(sum(cpu) / len(cpu), 1) if cpu else None}
    total = {k: counts[k] for k in TOPICS}
    for k in TOPICS:
        hz = [r[k + "_hz"] for r in warm]
        summary["streams"][k] = {"messages": total[k], "mean_hz": round(sum(hz) / len(hz), 3),
                                 "min_hz": round(min(hz), 3), "max_hz": round(max(hz), 3)}
    st = summary["streams"]["state"]
    summary["state_rate_error_pct"] = round(100.0 * (st["mean_hz"] - NOMINAL_HZ) / NOMINAL_HZ, 3)
    summary["state_rate_worst_window_error_pct"] = round(
        100.0 * max(abs(st["min_hz"] - NOMINAL_HZ), abs(st["max_hz"] - NOMINAL_HZ)) / NOMINAL_HZ, 3)
    windows = [m for _, m in stats]
    if windows:
        first, last = windows[0], windows[-1]
        summary["sim_bridge"] = {
            "control_steps": last.control_steps, "physics_steps": last.physics_steps,
            # counted by sim_bridge itself, state by state: the answer had not come when the next
            # state went out (from the first answered state on; a done state is followed at once by
            # the next episode's first and not counted), over the states of the sampled windows
            "states_unanswered": last.states_unanswered - first.states_unanswered,
            "states_in_windows": last.control_steps - first.control_steps,
            "watchdog_trips": last.watchdog_trips - first.watchdog_trips, "rejected_targets": last.rejected_targets,
            "foreign_targets": last.foreign_targets, "episodes": last.episode,
            "physics_rate_hz_mean": round(sum(m.physics_rate_hz for m in windows) / len(windows), 2),
            "tick_late_max_us": round(max(m.tick_late_max_us for m in windows), 1),
            # the worst tick of the 1 s windows in which an episode restarted (the simulation's reset
            # runs in the loop; a robot has none) and of the others
            "tick_late_max_us_restart_windows": round(max([m.tick_late_max_us for p, m in zip(windows, windows[1:])
                                                           if m.episode != p.episode] or [0.0]), 1),
            "tick_late_max_us_steady_windows": round(max([m.tick_late_max_us for p, m in zip(windows, windows[1:])
                                                          if m.episode == p.episode] or [0.0]), 1),
            "round_trip_median_us": round(pct([m.round_trip_median_us for m in windows if m.round_trip_samples], 0.5), 1),
            "round_trip_p99_us_worst_window": round(max([m.round_trip_p99_us for m in windows if m.round_trip_samples] or [0]), 1)}
    if a.bag:
        active = a.bag + ".active"
        for p in (a.bag, active):
            if os.path.exists(p):
                summary["bag_mb"] = round(os.path.getsize(p) / 1e6, 1)
    with open(os.path.join(a.out, "summary.yaml"), "w") as f:
        yaml.safe_dump(summary, f, sort_keys=False)
    print(yaml.safe_dump(summary, sort_keys=False))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        t = [r["t"] / 60.0 for r in rows]
        for n in NODES:
            key = n.strip("/").replace("/", "_") + "_rss_mb"
            ax[0].plot(t, [r[key] for r in rows], label=n)
        ax[0].set_ylabel("resident memory (MB)")
        ax[0].legend(fontsize=7, ncol=3)
        for k in TOPICS:
            ax[1].plot(t, [r[k + "_hz"] for r in rows], label=TOPICS[k][0])
        ax[1].axhline(NOMINAL_HZ, color="k", lw=0.5)
        ax[1].set_ylabel("messages/s (%.0f s windows)" % a.period)
        ax[1].set_xlabel("minutes")
        ax[1].legend(fontsize=7, ncol=2)
        fig.suptitle("soak: %.0f s of the realtime graph" % duration)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "soak.png"), dpi=90)
    except ImportError:
        print("[soak] matplotlib missing: no plot (scripts/install_deps.sh installs it)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
