#!/usr/bin/python3
"""The soak's second opinion on unanswered states, read off its bag rather than sim_bridge's
counters: for every recorded state between the first and the last recorded PD target (the
recorder connects to the two topics at different moments, and the graph stops at the end), whether
the target answering it (its episode and step) was recorded before the next state was. A done state
is followed at once by the next episode's first and is not counted. The times are the recorder's
receipt times, so its answer latencies include the recorder's own delay.

  scripts/soak_bag_check.py BAG [--summary SUMMARY.yaml]

Prints the figures; with --summary adds them to that file as `bag_check:`. Exit status 0 when the
bag was read (the verdict is the figures'), 1 when it could not be."""
import argparse
import sys

import rosbag
import yaml

from soak_monitor import pct  # the soak's one percentile (nearest rank), as in its summary


def check(bag_path, state_topic="/cassie/state", target_topic="/cassie/pd_target", end_margin_s=0.5):
    states, answered_at = [], {}
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, t in bag.read_messages(topics=[state_topic, target_topic]):
            if topic == state_topic:
                states.append((msg.episode, msg.step, t.to_sec(), msg.done))
            else:
                answered_at.setdefault((msg.episode, msg.step), t.to_sec())
    if not answered_at:
        return {"states": len(states), "checked": 0, "unanswered": 0,
                "note": "no PD target in the bag: nothing to check"}
    first, last = min(answered_at.values()), max(answered_at.values()) - end_margin_s
    checked, unanswered, latencies, examples = 0, 0, [], []
    for (episode, step, t, done), following in zip(states, states[1:]):
        if t < first or t > last:
            continue
        answer = answered_at.get((episode, step))
        if answer is not None:
            latencies.append(answer - t)
        if done:
            continue
        checked += 1
        if answer is None or answer > following[2]:
            unanswered += 1
            if len(examples) < 10:
                examples.append("episode %d step %d: %s" % (
                    episode, step, "no answer" if answer is None else "answered %.1f ms after" % (1e3 * (answer - t))))
    latencies.sort()
    out = {"states": len(states), "checked": checked, "unanswered": unanswered,
           "answer_latency_ms_median": round(1e3 * pct(latencies, 0.5), 3),
           "answer_latency_ms_p99": round(1e3 * pct(latencies, 0.99), 3),
           "answer_latency_ms_p999": round(1e3 * pct(latencies, 0.999), 3),
           "answer_latency_ms_max": round(1e3 * (latencies[-1] if latencies else float("nan")), 3)}
    if examples:
        out["unanswered_examples"] = examples
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag")
    ap.add_argument("--summary", default="", help="the soak's summary.yaml, to which bag_check is added")
    a = ap.parse_args()
    try:
        figures = check(a.bag)
    except (OSError, rosbag.ROSBagException) as e:
        print("soak_bag_check: cannot read %s: %s (did the recorder stop cleanly? `rosbag reindex` mends an "
              "unclosed bag)" % (a.bag, e), file=sys.stderr)
        return 1
    print(yaml.safe_dump({"bag_check": figures}, sort_keys=False), end="")
    if a.summary:
        with open(a.summary) as f:
            summary = yaml.safe_load(f) or {}
        summary["bag_check"] = figures
        with open(a.summary, "w") as f:
            yaml.safe_dump(summary, f, sort_keys=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
