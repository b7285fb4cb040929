#!/usr/bin/python3
"""rostest (actor_groups.test): three actor groups on one host feed one learner (issue 18).

Starts launch/actor_groups.launch (groups:=3: lockstep sim_bridges in /g0, /g1, /g2, and a
sac_trainer finding them with ~groups auto) on a small training file written by the test, and
follows the trainer's per-group counts on /diagnostics and its metrics.csv:
  - transitions from all three groups reach the learner, in about equal numbers (it steps them
    together);
  - /g1's sim_bridge SIGKILLed: the trainer drops /g1 (WARN) while /g0 and /g2 go on, and takes it
    back once roslaunch has respawned it (rejoins >= 1, its transitions rising again);
  - /g2's sim_bridge stalled (SIGSTOP past drop_after): dropped, and back once it goes on (SIGCONT);
  - the learner keeps learning through it: metrics rows after the rejoin, updates still running,
    and the training return of the last rows above that of the first.
"""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray

import graph_processes  # test/rostest/graph_processes.py

GROUPS = ["/g0", "/g1", "/g2"]
wait_for = graph_processes.wait_for


class Diagnostics:
    """the newest per-group status the trainer published: ns -> (level, transitions, drops, rejoins)"""

    def __init__(self, trainer="sac_trainer"):
        self.lock = threading.Lock()
        self.prefix = trainer + ": actor group "
        self.latest = {}
        self.values = {}  # ns -> every count the status carries
        self.sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self.on, queue_size=50)

    def on(self, msg):
        with self.lock:
            for s in msg.status:
                if not s.name.startswith(self.prefix):
                    continue
                v = {kv.key: int(kv.value) for kv in s.values}
                self.latest[s.hardware_id] = (s.level, v["transitions"], v["drops"], v["rejoins"])
                self.values[s.hardware_id] = dict(v, level=s.level)

    def get(self, ns):
        with self.lock:
            return self.latest.get(ns)

    def counts(self, ns):
        with self.lock:
            return dict(self.values.get(ns, {}))


def rows(run_dir):
    path = os.path.join(run_dir, "metrics.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        lines = f.read().splitlines()
    if len(lines) < 2:
        return []
    head = lines[0].split(",")
    return [dict(zip(head, (float(x) for x in ln.split(",")))) for ln in lines[1:] if ln]


class ActorGroups(unittest.TestCase):
    def test_three_groups_one_killed(self):
        rospy.init_node("test_actor_groups")
        pkg = rospkg.RosPack().get_path("cassie_irl")
        work = tempfile.mkdtemp(prefix="cassie_actor_groups_")
        cfg, run = os.path.join(work, "sac.yaml"), os.path.join(work, "run")
        graph_processes.long_sac_run(pkg, cfg, replay_capacity=100000)
        diag = Diagnostics()
        log = open(os.path.join(work, "launch.log"), "w")
        # drop after 2 s without a state; the killed bridge comes back 6 s later (so it is dropped first)
        proc = subprocess.Popen(["roslaunch", "cassie_irl", "actor_groups.launch", "groups:=3", "config:=" + cfg,
                                 "out_dir:=" + run, "drop_after:=2", "respawn_delay:=6"],
                                stdout=log, stderr=subprocess.STDOUT)
        try:
            every = lambda k: all((diag.get(g) or (0, 0))[1] >= k for g in GROUPS)  # noqa: E731
            self.assertTrue(wait_for(lambda: every(300), 240.0),
                            "not all three groups delivered 300 transitions: %s (see %s/launch.log)"
                            % ({g: diag.get(g) for g in GROUPS}, work))
            counts = [diag.get(g)[1] for g in GROUPS]
            self.assertLess(max(counts) - min(counts), 0.2 * max(counts) + 20,
                            "the groups are not stepped together: %s" % counts)
            pid = graph_processes.pid_of("/g1/sim_bridge", caller="/test_actor_groups")
            self.assertIsNotNone(pid, "/g1/sim_bridge is not running")
            os.kill(pid, signal.SIGKILL)
            t_kill = time.time()
            self.assertTrue(wait_for(lambda: (diag.get("/g1") or (0, 0, 0))[2] >= 1 and diag.get("/g1")[0] != 0,
                                     20.0), "the trainer did not drop the killed group: %s" % (diag.get("/g1"),))
            t_drop = time.time()
            during = {g: diag.get(g)[1] for g in ("/g0", "/g2")}
            g1_down = diag.get("/g1")[1]
            time.sleep(2.0)
            self.assertTrue(diag.get("/g1")[0] != 0, "/g1 back before its respawn")
            self.assertTrue(all(diag.get(g)[1] > during[g] + 20 for g in during),
                            "the other groups stopped while /g1 was away: %s -> %s"
                            % (during, {g: diag.get(g)[1] for g in during}))
            self.assertTrue(wait_for(lambda: diag.get("/g1")[3] >= 1 and diag.get("/g1")[0] == 0, 60.0),
                            "the respawned /g1 did not rejoin: %s" % (diag.get("/g1"),))
            t_back = time.time()
            steps_back = (rows(run) or [{"step": 0}])[-1]["step"]
            self.assertTrue(wait_for(lambda: diag.get("/g1")[1] > g1_down + 200, 60.0),
                            "/g1 delivers no transitions after the rejoin: %s" % (diag.get("/g1"),))
            # a stall: /g2's bridge stopped (SIGSTOP) past drop_after, then continued
            pid2 = graph_processes.pid_of("/g2/sim_bridge", caller="/test_actor_groups")
            self.assertIsNotNone(pid2, "/g2/sim_bridge is not running")
            os.kill(pid2, signal.SIGSTOP)
            try:
                self.assertTrue(wait_for(lambda: diag.get("/g2")[2] >= 1 and diag.get("/g2")[0] != 0, 20.0),
                                "the trainer did not drop the stalled /g2: %s" % (diag.get("/g2"),))
                time.sleep(2.0)
            finally:
                os.kill(pid2, signal.SIGCONT)
            t_cont = time.time()
            self.assertTrue(wait_for(lambda: diag.get("/g2")[3] >= 1 and diag.get("/g2")[0] == 0, 60.0),
                            "/g2 did not rejoin after its stall: %s" % (diag.get("/g2"),))
            t_stall_back = time.time()
            self.assertTrue(wait_for(lambda: len([r for r in rows(run) if r["step"] > steps_back + 3000]) > 0, 180.0),
                            "the learner logged nothing 3000 samples after the rejoin")
        finally:
            graph_processes.stop_launch(proc, 60)
            log.close()
        m = rows(run)
        after = [r for r in m if r["step"] > steps_back]
        self.assertTrue(after and all(r["updates_per_s"] > 0 for r in after[-3:]), "no updates after the rejoin")
        first = sum(r["train_return"] for r in m[:3]) / 3
        last = sum(r["train_return"] for r in m[-3:]) / 3
        self.assertGreater(last, first, "the training return did not rise: %.2f -> %.2f" % (first, last))
        with open(os.path.join(work, "launch.log")) as f:
            text = f.read()
        self.assertIsNotNone(re.search(r"actor group /g1 dropped", text))
        self.assertIsNotNone(re.search(r"actor group /g1 rejoined", text))
        final = {g: diag.get(g) for g in GROUPS}
        print("[actor_groups] 3 groups; /g1 killed, dropped after %.1f s, rejoined %.1f s after the kill; /g2 stalled "
              "past drop_after, rejoined %.1f s after it went on; transitions per group %s; %d samples in all, "
              "train return %.2f -> %.2f"
              % (t_drop - t_kill, t_back - t_kill, t_stall_back - t_cont, {g: v[1] for g, v in final.items()},
                 m[-1]["step"], first, last), flush=True)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("cassie_irl", "actor_groups", ActorGroups)
