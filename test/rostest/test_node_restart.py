#!/usr/bin/python3
"""rostest (node_restart.test): the realtime graph survives its nodes killed one at a time (issue 15,
deliverable 1: nodes killed and restarted inside a running graph).

The graph is launch/soak.launch - sim_bridge in realtime (2 kHz, SCHED_FIFO), the policy node with
the shipped expert on the reference, reward_net, feature_attribution, a bag recording - started by
the test with a roslaunch of its own (as test_respawn.py does), so that the launch file's respawn
attributes restart the killed nodes. feature_attribution needs a value decomposition: the test fits
one first on a few seconds of the same graph (walk.launch realtime, analyse_reward --epochs 20).

One at a time, with SIGKILL:
  reward_net, feature_attribution  respawned; the state, target and other monitor streams keep
                                   their rate meanwhile; the node answers again (lost: the steps
                                   it did not score)
  policy                           states keep flowing; sim_bridge's watchdog damps: the first
                                   state whose delivered torque is the damping law's rather than
                                   the last target's comes 50 ms (+ one control period of state
                                   resolution) after the state the policy last answered, both
                                   sim_bridge's stamps; the respawned policy answers and the robot
                                   walks again (100 steps without a fall)
  sim_bridge                       the policy damps: its first MODE_DAMPING target arrives 50 ms
                                   after the stamp of the last state (sim_bridge's clock) and it
                                   keeps damping until states return; the respawned bridge
                                   (episode 0 again) is answered by the same policy, reward_net and
                                   feature_attribution, and the robot walks again
Each case prints one [node_restart] line with its figures. Trainers are not in this graph: they
and the lockstep sim_bridge serving them are required (launch/sac_trainer.launch,
stage_two.launch); killed, they resume from their checkpoints (scripts/fault_injection.sh).
"""
import functools
import math
import os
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
from cassie_irl.msg import BridgeStats, CassieState, FeatureAttribution, PDTarget, RewardTerms

import graph_processes  # test/rostest/graph_processes.py

pid_of = functools.partial(graph_processes.pid_of, caller="/test_node_restart")
wait_for = graph_processes.wait_for

NS = "/cassie"
PERIOD = 0.03  # s: a state every 60 physics steps of 0.5 ms (config/sim_bridge.yaml control_steps)
# model/cassie_layout.h: the state joint each motor drives, and per leg motor (gear, motor-side
# torque limit N m, no-load rpm, published kd) - the damping command is kp = 0, tau = -kd qd
MOTOR_TO_JOINT = (0, 1, 2, 3, 6, 7, 8, 9, 10, 13)
LEG_SPECS = ((25.0, 4.5, 2900.0, 10.0), (25.0, 4.5, 2900.0, 10.0), (16.0, 12.2, 1300.0, 8.0),
             (16.0, 12.2, 1300.0, 9.6), (50.0, 0.9, 5500.0, 5.0))


def spec(m):
    return LEG_SPECS[m % 5]


def delivered(m, tau, qd):
    """the joint-side torque motor m delivers for a demand tau at joint speed qd (sim/motor_model.h)"""
    gear, tmax, rpm, _ = spec(m)
    limit = min(max(2.0 * tmax * (1.0 - abs(qd * gear) / (rpm * 2.0 * math.pi / 60.0)), 0.0), tmax)
    return gear * min(max(tau / gear, -limit), limit)


class Recorder:
    """every message of the graph's streams, with its arrival (time.time(): the clock of the stamps)"""

    def __init__(self):
        self.lock = threading.Lock()
        self.states, self.targets, self.rewards, self.attributions, self.stats = [], [], [], [], []
        rospy.Subscriber(NS + "/state", CassieState, self.on_state, queue_size=2000)
        rospy.Subscriber(NS + "/pd_target", PDTarget, self.on_target, queue_size=2000)
        rospy.Subscriber(NS + "/reward_net/reward", RewardTerms, self.on_scored, (self.rewards,), queue_size=2000)
        rospy.Subscriber(NS + "/feature_attribution/attribution", FeatureAttribution, self.on_scored,
                         (self.attributions,), queue_size=2000)
        rospy.Subscriber(NS + "/sim_bridge/stats", BridgeStats, self.on_stats, queue_size=10)

    def on_state(self, m):
        at = time.time()
        s = dict(at=at, stamp=m.header.stamp.to_sec(), key=(m.episode, m.step), done=m.done,
                 reason=m.done_reason, z=m.pelvis_pose.position.z,
                 q=[m.joint_position[j] for j in MOTOR_TO_JOINT] if len(m.joint_position) == 14 else None,
                 qd=[m.joint_velocity[j] for j in MOTOR_TO_JOINT] if len(m.joint_velocity) == 14 else None,
                 tau=list(m.motor_torque))
        with self.lock:
            self.states.append(s)

    def on_target(self, m):
        t = dict(at=time.time(), stamp=m.header.stamp.to_sec(), key=(m.episode, m.step), mode=m.mode,
                 who=m._connection_header.get("callerid", ""), q=list(m.position), qd=list(m.velocity),
                 kp=list(m.kp), kd=list(m.kd), ff=list(m.torque))
        with self.lock:
            self.targets.append(t)

    def on_scored(self, m, args):
        with self.lock:
            args[0].append(dict(at=time.time(), stamp=m.header.stamp.to_sec(), key=(m.episode, m.step)))

    def on_stats(self, m):
        with self.lock:
            self.stats.append((time.time(), m))

    def take(self, name, predicate=lambda x: True):
        with self.lock:
            return [x for x in getattr(self, name) if predicate(x)]






def max_gap(times, t0, t1):
    """the longest silence of a stream between t0 and t1"""
    ts = [t0] + sorted(t for t in times if t0 < t < t1) + [t1]
    return max(b - a for a, b in zip(ts, ts[1:]))


def rate(times, t0, t1):
    return sum(1 for t in times if t0 < t <= t1) / max(t1 - t0, 1e-9)


def walked(states, steps):
    """true when states (arrival order) hold `steps` control steps of one episode without a fall"""
    first = last = None
    for s in states:
        if first is None or s["key"][0] != first[0] or s["key"][1] < last[1]:
            first = s["key"]
        last = s["key"]
        if s["done"] and s["reason"] == CassieState.DONE_FELL:
            first = None
            continue
        if last[1] - first[1] >= steps:
            return True
    return False


def damped(state, target):
    """whether the torque delivered at this state is the damping command's rather than the target's"""
    if state["q"] is None or len(state["tau"]) != 10 or len(target["q"]) != 10:
        return None
    hold = damp = 0.0
    for m in range(10):
        q, qd, tau = state["q"][m], state["qd"][m], state["tau"][m]
        demand = target["kp"][m] * (target["q"][m] - q) + target["kd"][m] * (target["qd"][m] - qd) + target["ff"][m]
        hold += (tau - delivered(m, demand, qd)) ** 2
        damp += (tau - delivered(m, -spec(m)[3] * qd, qd)) ** 2
    return damp < hold


class NodeRestart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.slack = rospy.get_param("~slack", 0.1)
        cls.timeout = rospy.get_param("~command_timeout", 0.05)  # sim_bridge's and the policy's (0.05 both)
        cls.min_rate = rospy.get_param("~min_rate_fraction", 0.8)
        cls.work = tempfile.mkdtemp(prefix="cassie_node_restart_")
        cls.pkg = rospkg.RosPack().get_path("cassie_irl")
        cls.rec = Recorder()
        cls.log = open(os.path.join(cls.work, "graph.log"), "w")
        cls.launch = None
        # 1. a value decomposition for feature_attribution: a few seconds of the expert in realtime
        t0 = time.time()
        fit = subprocess.Popen(["roslaunch", "cassie_irl", "walk.launch", "mode:=realtime", "episode_steps:=150",
                                "bag:=" + os.path.join(cls.work, "fit.bag")], stdout=cls.log, stderr=subprocess.STDOUT)
        ok = wait_for(lambda: len(cls.rec.take("states", lambda s: s["at"] > t0)) > 250, 90.0)
        fit.send_signal(signal.SIGINT)
        try:
            fit.wait(timeout=30.0)
        except subprocess.TimeoutExpired:
            fit.kill()
        if not ok:
            raise RuntimeError("the fitting graph published no states (see %s/graph.log)" % cls.work)
        subprocess.run(["rosrun", "cassie_irl", "analyse_reward", os.path.join(cls.work, "fit.bag"), "--reward",
                        "config/rewards/reward_mlp.yaml", "--epochs", "20", "--out", os.path.join(cls.work, "fit")],
                       cwd=cls.pkg, stdout=cls.log, stderr=subprocess.STDOUT, check=True, timeout=120)
        # 2. the soak graph
        cls.launch = subprocess.Popen(["roslaunch", "cassie_irl", "soak.launch",
                                       "vdn_file:=" + os.path.join(cls.work, "fit", "vdn.pt"),
                                       "bag:=" + os.path.join(cls.work, "soak.bag")],
                                      stdout=cls.log, stderr=subprocess.STDOUT)
        cls.started = time.time()
        print("[node_restart] graph of launch/soak.launch started (fit %.1f s); logs in %s" %
              (cls.started - t0, cls.work), flush=True)

    @classmethod
    def tearDownClass(cls):
        if cls.launch is not None and cls.launch.poll() is None:
            cls.launch.send_signal(signal.SIGINT)
            try:
                cls.launch.wait(timeout=20.0)
            except subprocess.TimeoutExpired:
                cls.launch.kill()
        cls.log.close()
        for bag in ("fit.bag", "soak.bag", "soak.bag.active"):
            if os.path.exists(os.path.join(cls.work, bag)):
                os.remove(os.path.join(cls.work, bag))

    # ------------------------------------------------------------------ helpers
    def assertGraphAlive(self):
        self.assertIsNotNone(self.launch, "the graph was not started")
        self.assertIsNone(self.launch.poll(), "roslaunch of the graph ended (exit %s): a node marked required "
                          "died and took the graph down (see %s/graph.log)" % (self.launch.poll(), self.work))

    def arrivals(self, name, predicate=lambda x: True):
        return [x["at"] for x in self.rec.take(name, predicate)]

    def controls(self, x):
        return x["who"] == NS + "/policy" and x["mode"] == PDTarget.MODE_CONTROL

    def setUp(self):
        self.assertGraphAlive()
        # the whole graph answering: targets, rewards and attributions for the last second of states
        def steady():
            now = time.time()
            return (rate(self.arrivals("states"), now - 1.0, now) > 25 and
                    all(rate(self.arrivals(n, p), now - 1.0, now) > 25 for n, p in
                        (("targets", self.controls), ("rewards", lambda x: True), ("attributions", lambda x: True))))
        self.assertTrue(wait_for(steady, 90.0), "the graph is not answering every state (see %s/graph.log)" % self.work)
        time.sleep(1.0)

    def kill(self, name):
        pid = pid_of(name)
        self.assertIsNotNone(pid, "%s is not running" % name)
        os.kill(pid, signal.SIGKILL)
        return pid, time.time()

    def respawned(self, name, old):
        self.assertTrue(wait_for(lambda: self.launch.poll() is not None or pid_of(name) not in (None, old), 30.0),
                        "%s was not respawned within 30 s" % name)
        self.assertGraphAlive()
        return time.time()

    def lost(self, name, t0, t1):
        """steps whose state arrived in (t0, t1] and that `name` never answered"""
        answered = {x["key"] for x in self.rec.take(name)}
        if name == "targets":
            answered = {x["key"] for x in self.rec.take(name, self.controls)}
        return sum(1 for s in self.rec.take("states", lambda s: t0 < s["at"] <= t1 and not s["done"])
                   if s["key"] not in answered)

    def assertKeptPublishing(self, t0, t1, streams):
        for name, predicate in streams:
            times = self.arrivals(name, predicate)
            r, gap = rate(times, t0, t1), max_gap(times, t0, t1)
            self.assertGreater(r, self.min_rate / PERIOD, "%s: %.1f Hz while the node was gone" % (name, r))
            self.assertLess(gap, 0.5, "%s stopped for %.2f s while the node was gone" % (name, gap))

    def restartMonitor(self, node, stream, others):
        name = NS + "/" + node
        old, killed = self.kill(name)
        up = self.respawned(name, old)
        # the respawned node's first answer: a step whose next state was stamped after the kill
        self.assertTrue(wait_for(lambda: self.rec.take(stream, lambda x: x["stamp"] > killed), 30.0),
                        "%s does not answer after its restart" % node)
        back = min(x["at"] for x in self.rec.take(stream, lambda x: x["stamp"] > killed))
        time.sleep(2.0)
        self.assertKeptPublishing(killed, back, others)
        after = rate(self.arrivals(stream), back + 0.5, back + 2.0)
        self.assertGreater(after, 0.9 / PERIOD, "%s answers %.1f steps/s after its restart" % (node, after))
        lost = self.lost(stream, killed - 0.5, back + 1.0)
        state_rate = rate(self.arrivals("states"), killed, back)
        print("[node_restart] %s pid %d killed: respawned %.2f s later, answering again after %.2f s; %d steps "
              "unscored; states %.1f Hz meanwhile; after the restart %.1f answers/s" %
              (node, old, up - killed, back - killed, lost, state_rate, after), flush=True)
        self.assertLessEqual(lost, (back - killed) / PERIOD + 3)

    # ------------------------------------------------------------------ the kills
    def test_1_reward_net(self):
        self.restartMonitor("reward_net", "rewards",
                            (("states", lambda x: True), ("targets", self.controls), ("attributions", lambda x: True)))

    def test_2_feature_attribution(self):
        self.restartMonitor("feature_attribution", "attributions",
                            (("states", lambda x: True), ("targets", self.controls), ("rewards", lambda x: True)))

    def test_3_policy(self):
        name = NS + "/policy"
        # kill inside an episode (600 steps), not at its time limit: the damping is read in the episode
        # of the last target
        self.assertTrue(wait_for(lambda: 10 < self.rec.take("states")[-1]["key"][1] < 500, 30.0))
        trips_before = self.rec.stats[-1][1].watchdog_trips if self.rec.stats else 0
        old, killed = self.kill(name)
        up = self.respawned(name, old)
        # the respawned policy's first answer: a control target for a state stamped after the kill
        self.assertTrue(wait_for(lambda: self.rec.take("targets", lambda t: self.controls(t) and t["stamp"] > killed),
                                 30.0), "the respawned policy publishes no targets")
        first_new = min(self.rec.take("targets", lambda t: self.controls(t) and t["stamp"] > killed),
                        key=lambda t: t["stamp"])
        back = first_new["at"]
        self.assertTrue(wait_for(lambda: walked(self.rec.take("states", lambda s: s["at"] > back), 100), 30.0),
                        "the robot does not walk again (100 steps without a fall) after the policy's restart")
        time.sleep(1.2)  # a stats message after the recovery
        self.assertKeptPublishing(killed, back, (("states", lambda x: True),))

        # the last target of the killed policy, and the states until the new one answered
        old_targets = self.rec.take("targets", lambda t: self.controls(t) and t["at"] < killed + 0.2)
        self.assertTrue(old_targets, "no targets from the policy before the kill")
        last = max(old_targets, key=lambda t: t["stamp"])
        # the classifier sees the policy's commands as commands while it runs (the two laws differ)
        states = self.rec.take("states")
        before = [s for s in states if killed - 3.0 < s["at"] and s["stamp"] <= last["stamp"]]
        answers = {t["key"]: t for t in old_targets}
        verdicts = [damped(s, answers[(s["key"][0], s["key"][1] - 1)]) for s in before
                    if (s["key"][0], s["key"][1] - 1) in answers]
        verdicts = [v for v in verdicts if v is not None]
        self.assertGreater(len(verdicts), 50)
        self.assertLessEqual(sum(verdicts), 0.05 * len(verdicts), "running states taken for damping")
        gone = sorted((s for s in states if last["stamp"] < s["stamp"] < first_new["stamp"] and
                       s["key"][0] == last["key"][0]), key=lambda s: s["stamp"])
        verdicts = [(s, damped(s, last)) for s in gone]
        first_damped = next((s for s, v in verdicts if v), None)
        self.assertIsNotNone(first_damped, "sim_bridge held the dead policy's last target: no damped state")
        latency = first_damped["stamp"] - last["stamp"]
        after = [v for s, v in verdicts if s["stamp"] >= first_damped["stamp"]]
        trips = self.rec.stats[-1][1].watchdog_trips - trips_before
        unanswered = self.lost("targets", killed, back)
        print("[node_restart] policy pid %d killed: first damped state %.0f ms after the state it last answered "
              "(sim_bridge stamps, %.0f ms state period), %d/%d states of that episode damped after it, "
              "%d watchdog trips; respawned %.2f s later, answering after %.2f s; %d states unanswered; "
              "states %.1f Hz meanwhile; walking again" %
              (old, latency * 1e3, PERIOD * 1e3, sum(after), len(after), trips, up - killed, back - killed,
               unanswered, rate(self.arrivals("states"), killed, back)), flush=True)
        # not before the timeout (a state still under the last target), within timeout + two periods
        self.assertGreater(latency, self.timeout - PERIOD)
        self.assertLess(latency, self.timeout + 2 * PERIOD + self.slack)
        self.assertGreaterEqual(sum(after), 0.8 * len(after), "the dead policy's target came back")
        self.assertGreaterEqual(trips, 1, "BridgeStats counts no watchdog trip")

    def test_4_sim_bridge(self):
        name = NS + "/sim_bridge"
        monitors = {n: pid_of(NS + "/" + n) for n in ("policy", "reward_net", "feature_attribution")}
        old, killed = self.kill(name)
        up = self.respawned(name, old)
        self.assertTrue(wait_for(lambda: self.rec.take("states", lambda s: s["stamp"] > killed), 30.0),
                        "no states from the respawned sim_bridge")
        first_state = min(self.rec.take("states", lambda s: s["stamp"] > killed), key=lambda s: s["stamp"])
        back = first_state["at"]
        answered = {}
        for stream, pred in (("targets", self.controls), ("rewards", lambda x: True), ("attributions", lambda x: True)):
            self.assertTrue(wait_for(lambda: self.rec.take(stream, lambda x: pred(x) and x["stamp"] >= first_state["stamp"]),
                                     30.0), "no %s for the respawned sim_bridge's states" % stream)
            answered[stream] = min(x["at"] for x in self.rec.take(stream, lambda x: pred(x) and x["stamp"] >= first_state["stamp"]))
        self.assertTrue(wait_for(lambda: walked(self.rec.take("states", lambda s: s["at"] > back), 100), 30.0),
                        "the robot does not walk again (100 steps without a fall) after sim_bridge's restart")
        for n, pid in monitors.items():
            self.assertEqual(pid_of(NS + "/" + n), pid, "%s was restarted too" % n)

        # the policy's watchdog: damping 50 ms after the last state it received, until states return.
        # That state is the last one it answered: the test's own subscriber may have received one
        # more that the kill kept from the policy (a clean-clone CI run measured 25 ms from it)
        last_stamp = max(t["stamp"] for t in self.rec.take("targets", lambda t: self.controls(t) and
                                                           t["stamp"] <= killed))
        damping = [t["at"] for t in self.rec.take("targets", lambda t: t["who"] == NS + "/policy" and
                                                  t["mode"] == PDTarget.MODE_DAMPING and last_stamp < t["at"] < back)]
        self.assertTrue(damping, "the policy sent no damping command while sim_bridge was gone")
        latency = min(damping) - last_stamp
        gap = max_gap(damping, min(damping), back)
        controls = self.rec.take("targets", lambda t: self.controls(t) and min(damping) < t["at"] < back)
        print("[node_restart] sim_bridge pid %d killed: the policy's first damping target %.1f ms after the last "
              "state's stamp, %d damping targets (%.0f Hz, longest gap %.0f ms) until states returned; respawned "
              "%.2f s later, states again after %.2f s (%d states not produced), policy/reward/attribution "
              "answering after %.2f/%.2f/%.2f s; walking again" %
              (old, latency * 1e3, len(damping), rate(damping, min(damping), back), gap * 1e3, up - killed,
               back - killed, round((first_state["stamp"] - last_stamp) / PERIOD) - 1, answered["targets"] - killed,
               answered["rewards"] - killed, answered["attributions"] - killed), flush=True)
        self.assertGreater(latency, self.timeout - 0.001, "the policy damped before its stale timeout")
        self.assertLess(latency, self.timeout + 0.005 + self.slack)
        self.assertLess(gap, 0.25, "the policy stopped damping while no state came")
        self.assertEqual(len(controls), 0, "the policy sent control targets without states")


if __name__ == "__main__":
    rospy.init_node("test_node_restart")
    rostest.rosrun("cassie_irl", "node_restart", NodeRestart)
