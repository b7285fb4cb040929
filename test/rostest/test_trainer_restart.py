#!/usr/bin/python3
"""rostest (trainer_restart.test): the trainer nodes killed inside their graph resume (issues 15 and 19).

Each case starts the trainer's own launch file with a roslaunch of its own, on a small training
file written by the test (checkpoints every 600 samples), and listens to the weights it publishes:
  sac_trainer   launch/sac_trainer.launch: the trainer acting through a lockstep sim_bridge;
  ipmd_trainer  launch/stage_two.launch on a demonstration bag the test records first
                (launch/demonstrations.launch, the shipped expert, one short episode).
After the first published version the trainer is SIGKILLed at a random moment; the launch ends
(the trainer is required). The same launch started again must:
  - resume from the newest checkpoint (the trainer's log says so, at a step no earlier than the
    last published weights' and no more than one checkpoint interval behind the metrics logged);
  - finish the run: metrics.csv holds each logged step exactly once, in order;
  - publish versions that go on rising across the kill, latched, with the samples they were
    trained on rising too (the reward as well for IPMD).
Each case prints one [trainer_restart] line with its figures.
"""
import functools
import os
import random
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
import yaml
from cassie_irl.msg import NetworkWeights

import graph_processes  # test/rostest/graph_processes.py

pid_of = functools.partial(graph_processes.pid_of, caller="/test_trainer_restart")
wait_for = graph_processes.wait_for

INTERVAL = 600     # samples between checkpoints
TOTAL = 2400       # samples of each run
LOG_EVERY = 200






def small_config(src, dst, overrides):
    with open(src) as f:
        c = yaml.safe_load(f)
    c["sac"]["batch"] = 64
    c["learner"].update({"total_steps": TOTAL, "start_steps": 200, "update_after": 200, "replay_capacity": 20000,
                         "eval_every": 0, "eval_episodes": 1, "checkpoint_every": INTERVAL,
                         "log_every": LOG_EVERY, "concurrent": True})
    for section, values in overrides.items():
        c[section].update(values)
    with open(dst, "w") as f:
        yaml.safe_dump(c, f)


def logged_steps(run_dir):
    path = os.path.join(run_dir, "metrics.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = f.read().splitlines()[1:]
    return [int(r.split(",")[0]) for r in rows if r]


class Weights:
    """every NetworkWeights message on the given topics, with its arrival time"""

    def __init__(self, topics):
        self.lock = threading.Lock()
        self.got = {t: [] for t in topics}
        self.subs = [rospy.Subscriber(t, NetworkWeights, self.on, callback_args=t, queue_size=20) for t in topics]

    def on(self, m, topic):
        with self.lock:
            self.got[topic].append((time.time(), m.version, m.trained_steps, m.kind, len(m.yaml)))

    def take(self, topic, after=0.0):
        with self.lock:
            return [x for x in self.got[topic] if x[0] > after]


class TrainerRestart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_trainer_restart")
        cls.pkg = rospkg.RosPack().get_path("cassie_irl")
        cls.work = tempfile.mkdtemp(prefix="cassie_trainer_restart_")
        cls.weights = Weights(["/sac/policy_weights", "/ipmd/policy_weights", "/ipmd/reward_weights"])
        cls.rng = random.Random(15)

    @classmethod
    def tearDownClass(cls):
        for root, _, files in os.walk(cls.work):
            for f in files:
                if f.endswith((".bag", ".bin", ".pt")):
                    os.remove(os.path.join(root, f))

    def launch(self, args, log_name):
        log = open(os.path.join(self.work, log_name), "a")
        return subprocess.Popen(["roslaunch"] + args, stdout=log, stderr=subprocess.STDOUT), log

    def stop(self, proc, timeout=30.0):
        graph_processes.stop_launch(proc, timeout)

    def run_case(self, name, node, args, topics, run_dir):
        log_name = name + ".log"
        # sitting 1: until the first published version, then SIGKILL at a random moment
        t0 = time.time()
        proc, log = self.launch(args, log_name)
        try:
            self.assertTrue(wait_for(lambda: self.weights.take(topics[0], t0), 240.0),
                            "%s published no weights on %s (see %s/%s)" % (node, topics[0], self.work, log_name))
            time.sleep(self.rng.uniform(0.2, 2.0))
            pid = pid_of(node)
            self.assertIsNotNone(pid, "%s is not running" % node)
            os.kill(pid, signal.SIGKILL)
            t_kill = time.time()
            # required: the launch ends with its trainer
            ended = wait_for(lambda: proc.poll() is not None, 30.0)
        finally:
            self.stop(proc)
            log.close()
        self.assertTrue(ended, "roslaunch kept running after its required %s was killed" % node)
        before = {t: self.weights.take(t, t0) for t in topics}
        last_version = max(v for _, v, _, _, _ in before[topics[0]])
        last_trained = max(s for _, _, s, _, _ in before[topics[0]])
        logged_before = logged_steps(run_dir)
        # sitting 2: the same launch, to the end of the run
        t1 = time.time()
        proc, log = self.launch(args, log_name)
        try:
            finished = wait_for(lambda: proc.poll() is not None, 400.0)
        finally:
            self.stop(proc)
            log.close()
        with open(os.path.join(self.work, log_name)) as f:
            text = f.read()
        self.assertTrue(finished, "%s did not finish its run after the restart (see %s/%s)" % (node, self.work, log_name))
        m = re.search(r"resumed from (\S+) at step (\d+)", text)
        self.assertIsNotNone(m, "%s did not resume after the kill (see %s/%s)" % (node, self.work, log_name))
        resumed = int(m.group(2))
        self.assertGreaterEqual(resumed, last_trained, "resumed behind the last published weights")
        lost = (max(logged_before) if logged_before else 0) - resumed
        self.assertLess(lost, INTERVAL, "more than one checkpoint interval lost")
        steps = logged_steps(run_dir)
        self.assertEqual(steps, sorted(set(steps)), "metrics.csv rows duplicated or out of order: %s" % steps)
        self.assertEqual(steps, list(range(LOG_EVERY, TOTAL + 1, LOG_EVERY)), "metrics.csv rows missing")
        for t in topics:
            after = self.weights.take(t, t1)
            self.assertTrue(after, "no weights on %s after the restart" % t)
            self.assertGreater(min(v for _, v, _, _, _ in after), max(v for _, v, _, _, _ in before[t]),
                               "%s: versions started again after the restart" % t)
            self.assertGreater(min(s for _, _, s, _, _ in after), max(s for _, _, s, _, _ in before[t]))
            self.assertTrue(all(n > 0 for *_, n in after), "empty weights published on %s" % t)
        final = self.weights.take(topics[0], t1)
        print("[trainer_restart] %s: killed %.1f s after its first version (version %d at %d samples; %d rows logged),"
              " resumed at step %d (%d samples lost), finished %d samples; versions after the restart %s"
              % (node, t_kill - before[topics[0]][0][0], last_version, last_trained, len(logged_before), resumed,
                 max(lost, 0), steps[-1], [v for _, v, _, _, _ in final]), flush=True)

    def test_1_sac_trainer(self):
        cfg = os.path.join(self.work, "sac.yaml")
        run = os.path.join(self.work, "sac_run")
        small_config(os.path.join(self.pkg, "config/sac_imitation.yaml"), cfg, {})
        self.run_case("sac", "/sac_trainer",
                      ["cassie_irl", "sac_trainer.launch", "config:=" + cfg, "out_dir:=" + run],
                      ["/sac/policy_weights"], run)

    def test_2_ipmd_trainer(self):
        bag = os.path.join(self.work, "demos.bag")
        rec, log = self.launch(["cassie_irl", "demonstrations.launch", "bag:=" + bag, "episodes:=2",
                                "episode_steps:=150", "policy_file:=config/policies/expert_mlp.yaml"],
                               "demos.log")
        try:
            self.assertTrue(wait_for(lambda: os.path.exists(bag), 180.0),
                            "no demonstration bag (see %s/demos.log)" % self.work)
        finally:
            self.stop(rec)
            log.close()
        cfg = os.path.join(self.work, "ipmd.yaml")
        run = os.path.join(self.work, "ipmd_run")
        small_config(os.path.join(self.pkg, "config/ipmd_cassie.yaml"), cfg, {"ipmd": {"reward_batch": 64}})
        self.run_case("ipmd", "/ipmd_trainer",
                      ["cassie_irl", "stage_two.launch", "bag:=" + bag, "config:=" + cfg, "out_dir:=" + run],
                      ["/ipmd/reward_weights", "/ipmd/policy_weights"], run)


if __name__ == "__main__":
    rostest.rosrun("cassie_irl", "trainer_restart", TrainerRestart)
