#!/usr/bin/python3
"""rostest (actor_groups_local.test): actor groups whose own policy nodes act (issue 18).

Starts launch/actor_groups.launch with groups:=2 acting:=local max_rate:=150 (each group paced to
150 steps/s, so that the test leaves CPU to whatever runs beside it): each group is a lockstep sim_bridge
and a policy node (mode imitation, no policy file, ~explore) in /g0 and /g1; sac_trainer (~acting
local) publishes its stochastic actor before the first sample and every weights_every samples, and
learns from the groups' states and PD targets. The test checks:
  - both policy nodes switch to the published actor and keep switching to newer versions (their
    /rosout lines), and the versions on the trainer's topic keep rising;
  - transitions from both groups reach the learner (per-group counts on /diagnostics), and nearly
    every state is answered by the policy (few `unanswered`: only the damping before the first
    actor arrived);
  - the policies explore, each with its own random stream: every episode starts from the same
    state (the reference's first pose, no noise), where the actor's mean gives one target per
    version (several episodes share a version), yet the first targets of the episodes all differ,
    within a group and between the groups;
  - the learner learns from them: the training return of the last metrics rows above the first.
A second case runs stage two so: ipmd_trainer (acting local, on a demonstration bag the test records
first) publishes its actor on /ipmd/actor_weights, both policy nodes keep switching to it, and the
trainer takes both groups' transitions to the end of a 4000-sample run.
"""
import os
import re
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from rosgraph_msgs.msg import Log

from cassie_irl.msg import NetworkWeights, PDTarget

import graph_processes  # test/rostest/graph_processes.py
from test_actor_groups import Diagnostics, rows

GROUPS = ["/g0", "/g1"]
wait_for = graph_processes.wait_for


class Watch:
    """the policy nodes' switches (from /rosout), the trainer's published versions, and each group's
    PD targets answering the first state of an episode"""

    def __init__(self, actor_topic="/sac/actor_weights"):
        self.lock = threading.Lock()
        self.switched = {g: [] for g in GROUPS}
        self.published = []
        self.first = {g: [] for g in GROUPS}
        self.subs = [rospy.Subscriber("/rosout", Log, self.on_log, queue_size=200),
                     rospy.Subscriber(actor_topic, NetworkWeights, self.on_weights, queue_size=10)]
        for g in GROUPS:
            self.subs.append(rospy.Subscriber(g + "/pd_target", PDTarget, self.on_target, callback_args=g,
                                              queue_size=2000))

    def snapshot(self):
        """copies of what was seen so far: switched versions and first targets per group, published actors"""
        with self.lock:
            return ({g: list(v) for g, v in self.switched.items()}, list(self.published),
                    {g: list(v) for g, v in self.first.items()})

    def close(self):
        for sub in self.subs:
            sub.unregister()

    def on_log(self, msg):
        m = re.search(r"switched to policy weights version (\d+)", msg.msg)
        for g in GROUPS:
            if m and msg.name == g + "/policy":
                with self.lock:
                    self.switched[g].append(int(m.group(1)))

    def on_weights(self, msg):
        with self.lock:
            self.published.append((msg.version, msg.trained_steps, "output: squashed_gaussian" in msg.yaml))

    def on_target(self, msg, g):
        if msg.mode != PDTarget.MODE_CONTROL or msg.step != 0:
            return
        with self.lock:
            if len(self.first[g]) < 30:
                self.first[g].append(list(msg.position))


class ActorGroupsLocal(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_actor_groups_local")

    def test_policy_nodes_act(self):
        pkg = rospkg.RosPack().get_path("cassie_irl")
        work = tempfile.mkdtemp(prefix="cassie_actor_groups_local_")
        cfg, run = os.path.join(work, "sac.yaml"), os.path.join(work, "run")
        graph_processes.long_sac_run(pkg, cfg, replay_capacity=100000)
        diag, watch = Diagnostics(), Watch()
        log = open(os.path.join(work, "launch.log"), "w")
        proc = subprocess.Popen(["roslaunch", "cassie_irl", "actor_groups.launch", "groups:=2", "acting:=local",
                                 "weights_every:=500", "max_rate:=150", "config:=" + cfg, "out_dir:=" + run],
                                stdout=log, stderr=subprocess.STDOUT)
        t0 = time.time()
        try:
            every = lambda k: all(diag.counts(g).get("transitions", 0) >= k for g in GROUPS)  # noqa: E731
            self.assertTrue(wait_for(lambda: every(3000), 300.0),
                            "not both groups delivered 3000 transitions: %s (see %s/launch.log)"
                            % ({g: diag.counts(g) for g in GROUPS}, work))
            self.assertTrue(wait_for(lambda: all(len(watch.switched[g]) >= 4 for g in GROUPS), 60.0),
                            "the policy nodes did not keep switching to new actors: %s" % watch.switched)
            self.assertTrue(wait_for(lambda: len([r for r in rows(run) if r["step"] >= 7000]) > 0, 180.0),
                            "the learner logged nothing past 7000 samples")
        finally:
            graph_processes.stop_launch(proc, 60)
            log.close()
        wall = time.time() - t0
        switched, published, first = watch.snapshot()
        versions = [v for v, _, _ in published]
        self.assertTrue(published and all(s for _, _, s in published),
                        "the trainer published an actor without its stochastic head: %s" % published[:3])
        self.assertEqual(versions, sorted(versions), "published versions not rising: %s" % versions)
        for g in GROUPS:
            self.assertEqual(switched[g], sorted(switched[g]), "%s switched back to an older actor: %s"
                             % (g, switched[g]))
            self.assertGreaterEqual(max(switched[g]), max(versions) - 3,
                                    "%s does not act with the newest actor: switched to %s, published up to %d"
                                    % (g, switched[g][-3:], max(versions)))
        final = {g: diag.counts(g) for g in GROUPS}
        for g in GROUPS:
            c = final[g]
            self.assertLess(c.get("unanswered", 0), 0.05 * c["transitions"] + 50,
                            "%s: too many states without the policy's answer: %s" % (g, c))
        starts = first["/g0"] + first["/g1"]
        self.assertTrue(all(len(first[g]) >= 10 for g in GROUPS), "too few episodes started under the policy: %s"
                        % {g: len(v) for g, v in first.items()})
        pairs = [(i, j) for i in range(len(starts)) for j in range(i + 1, len(starts))]
        same = sum(1 for i, j in pairs if max(abs(a - b) for a, b in zip(starts[i], starts[j])) < 1e-9)
        self.assertEqual(same, 0, "%d of %d pairs of first targets are equal: the policies do not explore, or the "
                         "groups share a random stream" % (same, len(pairs)))
        m = rows(run)
        first_return = sum(r["train_return"] for r in m[:3]) / 3
        last_return = sum(r["train_return"] for r in m[-3:]) / 3
        self.assertGreater(last_return, first_return,
                           "the training return did not rise: %.2f -> %.2f" % (first_return, last_return))
        print("[actor_groups_local] 2 groups acting with their own policy nodes; %d actor versions published, "
              "policy nodes switched %s times (newest %s); transitions %s, unanswered %s; the first targets of %d "
              "episodes all differ; %d samples in %.0f s, train return %.2f -> %.2f"
              % (len(published), {g: len(v) for g, v in switched.items()}, {g: v[-1] for g, v in switched.items()},
                 {g: c["transitions"] for g, c in final.items()}, {g: c.get("unanswered") for g, c in final.items()},
                 len(starts), m[-1]["step"], wall, first_return, last_return), flush=True)
        watch.close()
        diag.sub.unregister()
        shutil.rmtree(work, ignore_errors=True)

    def test_stage_two_policy_nodes_act(self):
        """ipmd_trainer acting local (stage two): the policy nodes act with the actor it publishes on
        /ipmd/actor_weights, and the trainer takes every group's transitions. On a demonstration bag
        the test records first; a short run (its learning is the stage-two tests' business)"""
        work = tempfile.mkdtemp(prefix="cassie_actor_groups_local_ipmd_")
        bag, run = os.path.join(work, "demos.bag"), os.path.join(work, "run")
        log = open(os.path.join(work, "launch.log"), "w")
        rec = subprocess.Popen(["roslaunch", "cassie_irl", "demonstrations.launch", "bag:=" + bag, "episodes:=2",
                                "episode_steps:=150", "policy_file:=config/policies/expert_mlp.yaml"],
                               stdout=log, stderr=subprocess.STDOUT)
        try:
            self.assertTrue(wait_for(lambda: os.path.exists(bag), 180.0), "no demonstration bag (see %s)" % work)
        finally:
            graph_processes.stop_launch(rec, 60)
        diag, watch = Diagnostics("ipmd_trainer"), Watch("/ipmd/actor_weights")
        proc = subprocess.Popen(["roslaunch", "cassie_irl", "actor_groups.launch", "trainer:=ipmd_trainer",
                                 "bag:=" + bag, "groups:=2", "acting:=local", "weights_every:=500", "max_rate:=150",
                                 "steps:=4000", "out_dir:=" + run], stdout=log, stderr=subprocess.STDOUT)
        t0 = time.time()
        try:
            self.assertTrue(wait_for(lambda: proc.poll() is not None, 300.0),
                            "ipmd_trainer did not finish its 4000 samples (see %s/launch.log)" % work)
        finally:
            graph_processes.stop_launch(proc, 60)
            log.close()
        wall = time.time() - t0
        switched, published, _ = watch.snapshot()
        final = {g: diag.counts(g) for g in GROUPS}
        self.assertTrue(published and all(s for _, _, s in published),
                        "ipmd_trainer published no actor with its stochastic head: %s" % published[:3])
        for g in GROUPS:
            self.assertGreaterEqual(len(switched[g]), 4, "%s did not keep switching to ipmd's actors: %s"
                                    % (g, switched[g]))
            self.assertEqual(switched[g], sorted(switched[g]))
            self.assertGreater(final[g].get("transitions", 0), 500, "%s delivered too few transitions: %s"
                               % (g, final[g]))
        m = rows(run)
        # the last step of the groups arrives together: a run may end up to one sample per other group past its budget
        self.assertTrue(m and 4000 <= m[-1]["step"] < 4000 + len(GROUPS),
                        "metrics.csv does not end at 4000 samples: %s" % m[-1:])
        print("[actor_groups_local] ipmd_trainer: %d actor versions published, policy nodes switched %s times; "
              "transitions %s, unanswered %s; %d samples in %.0f s"
              % (len(published), {g: len(v) for g, v in switched.items()},
                 {g: c.get("transitions") for g, c in final.items()}, {g: c.get("unanswered") for g, c in final.items()},
                 m[-1]["step"], wall), flush=True)
        watch.close()
        diag.sub.unregister()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("cassie_irl", "actor_groups_local", ActorGroupsLocal)
